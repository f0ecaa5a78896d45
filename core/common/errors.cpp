#include "core/common/errors.h"

namespace ms {

FileError::FileError(const std::filesystem::path& file, const std::string& what)
    : Error(file.string() + ": " + what), file_(file) {}

ParseError::ParseError(const std::filesystem::path& file, const std::string& location, const std::string& what)
    : Error(file.string() + (location.empty() ? "" : ", " + location) + ": " + what),
      file_(file),
      location_(location) {}

}  // namespace ms
