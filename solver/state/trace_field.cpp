#include "solver/state/trace_field.hpp"

#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace sph::solver {

bool trace_field_requested() {
  const char* v = std::getenv("BREAKWATER_TRACE_FIELD");
  return v != nullptr && std::strcmp(v, "1") == 0;
}

void fill_trace(ParticleState& s) {
  s.set_has(Field::trace, true);
  s.trace.resize(s.owned);
  for (std::size_t r = 0; r < s.owned; ++r) s.trace[r] = trace_value(s.id[r]);
}

void check_trace(const ParticleState& s, const char* where) {
  if (!s.has(Field::trace) || s.trace.size() != s.size())
    throw Error(std::string("trace field ") + where + ": " + std::to_string(s.trace.size()) +
                " values for " + std::to_string(s.size()) + " rows");
  for (std::size_t r = 0; r < s.size(); ++r) {
    if (s.trace[r] == trace_value(s.id[r])) continue;
    throw Error(std::string("trace field ") + where + ": row " + std::to_string(r) + " (" +
                (r < s.owned ? "owned" : "halo") + ", particle id " + std::to_string(s.id[r]) +
                ") holds " + std::to_string(s.trace[r]) + ", not its id's value " +
                std::to_string(trace_value(s.id[r])));
  }
}

}  // namespace sph::solver
