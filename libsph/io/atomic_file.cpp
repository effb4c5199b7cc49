#include "io/atomic_file.hpp"

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.hpp"

namespace sph {

std::string temporary_path_for(const std::string& final_path) {
  const std::filesystem::path p(final_path);
  return (p.parent_path() / ("." + p.filename().string() + ".tmp" + std::to_string(::getpid())))
      .string();
}

void commit_temporary(const std::string& temporary, const std::string& final_path) {
  std::error_code ec;
  std::filesystem::rename(temporary, final_path, ec);
  if (ec) {
    discard_temporary(temporary);
    throw IoError(final_path, "cannot rename the finished file into place: " + ec.message());
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = temporary_path_for(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw IoError(path, "cannot create the file (does the directory exist and is it writable?)");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      discard_temporary(tmp);
      throw IoError(path, "write failed (disk full?)");
    }
  }
  commit_temporary(tmp, path);
}

void discard_temporary(const std::string& temporary) noexcept {
  std::error_code ec;
  std::filesystem::remove(temporary, ec);
}

}  // namespace sph
