#pragma once
// Every output file is written under a temporary name in its final folder and then renamed over
// the final name (rename is atomic on POSIX), so a reader or a crash never sees half a file.
#include <filesystem>
#include <functional>
#include <string>

class vtkXMLWriter;
class vtkDataObject;

namespace ballast::coupling {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Calls write(tmpPath) and renames tmpPath to path; throws OutputError naming the file.
void writeAtomically(const std::filesystem::path& path, const std::function<bool(const std::string& tmp)>& write);
void writeTextAtomically(const std::filesystem::path& path, const std::string& text);
void writeVtkAtomically(const std::filesystem::path& path, vtkXMLWriter& writer, vtkDataObject* data);

// Creates dir if needed and checks that a file can be written there; throws OutputError.
void prepareOutputDirectory(const std::filesystem::path& dir);

}  // namespace ballast::coupling
