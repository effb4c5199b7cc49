#include "vtk/vtp_writer.hpp"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <system_error>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace sph {

void write_vtp(const std::string& file, vtkPolyData* poly, VtpCompressor compressor,
               const std::string& reported_path) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(poly);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw bytes after the XML, not base64
  writer->SetHeaderTypeToUInt64();  // block sizes past 4 GiB
  if (compressor == VtpCompressor::kLz4)
    writer->SetCompressorTypeToLZ4();
  else
    writer->SetCompressorTypeToZLib();
  errno = 0;
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    const int err = errno;
    const std::string as =
        file != reported_path ? " (as its temporary " + file + ")" : std::string();
    throw IoError(reported_path,
                  "VTK could not write the file" + as +
                      (err != 0 ? ": " + std::generic_category().message(err)
                                : std::string(": disk full or directory not writable?")));
  }
}

void write_vtp_atomically(const std::string& path, vtkPolyData* poly, VtpCompressor compressor) {
  const std::string temporary = temporary_path_for(path);
  try {
    write_vtp(temporary, poly, compressor, path);
  } catch (...) {
    discard_temporary(temporary);
    throw;
  }
  commit_temporary(temporary, path);
}

}  // namespace sph
