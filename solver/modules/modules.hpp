#pragma once
// The solver's step modules (solver/run/step_module.hpp), one per file of this folder. Each
// make_* returns the module when the case asks for it, else null; make_step_modules()
// (modules.cpp) lists them in hook order.

#include <memory>

#include "solver/run/step_module.hpp"

namespace sph::solver {

std::unique_ptr<StepModule> make_fault_module(const Run& run);      ///< BREAKWATER_FAULT
std::unique_ptr<StepModule> make_mdbc_module(const Run& run);       ///< Boundary 2, NoPenetration
std::unique_ptr<StepModule> make_sps_module(const Run& run);        ///< ViscoTreatment 2
std::unique_ptr<StepModule> make_trace_module(const Run& run);      ///< BREAKWATER_TRACE_FIELD
std::unique_ptr<StepModule> make_gauge_module(const Run& run);      ///< <special><gauges>
std::unique_ptr<StepModule> make_shifting_module(const Run& run);   ///< Shifting 1 to 3
std::unique_ptr<StepModule> make_motion_module(const Run& run);     ///< <motion>, wave paddles
std::unique_ptr<StepModule> make_floating_module(const Run& run);   ///< <floatings>
std::unique_ptr<StepModule> make_damping_module(const Run& run);    ///< <damping>
std::unique_ptr<StepModule> make_exclusion_module(const Run& run);  ///< always
std::unique_ptr<StepModule> make_balance_module(const Run& run);    ///< several ranks

}  // namespace sph::solver
