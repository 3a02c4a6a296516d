#include "coupling/output/AtomicFile.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <vtkDataObject.h>
#include <vtkXMLWriter.h>

namespace ballast::coupling {

namespace fs = std::filesystem;

void writeAtomically(const fs::path& path, const std::function<bool(const std::string& tmp)>& write) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
  bool ok = false;
  try {
    ok = write(tmp.string());
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  if (!ok) {
    fs::remove(tmp, ec);
    throw OutputError("cannot write " + path.string() + " (disk full or folder not writable?)");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw OutputError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

void writeTextAtomically(const fs::path& path, const std::string& text) {
  writeAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    return bool(out);
  });
}

void writeVtkAtomically(const fs::path& path, vtkXMLWriter& writer, vtkDataObject* data) {
  writeAtomically(path, [&](const std::string& tmp) {
    writer.SetInputData(data);
    writer.SetFileName(tmp.c_str());
    writer.SetDataModeToAppended();
    writer.SetCompressorTypeToZLib();
    return writer.Write() == 1 && writer.GetErrorCode() == 0;
  });
}

void prepareOutputDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("output folder " + dir.string() + " cannot be created: " + ec.message());
  const fs::path probe = dir / (".write-test." + std::to_string(::getpid()));
  {
    std::ofstream out(probe);
    out << "x";
    out.flush();
    if (!out) {
      fs::remove(probe, ec);
      throw OutputError("output folder " + dir.string() + " is not writable: " + std::strerror(errno));
    }
  }
  fs::remove(probe, ec);
}

}  // namespace ballast::coupling
