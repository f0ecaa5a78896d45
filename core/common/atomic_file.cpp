#include "core/common/atomic_file.h"

#include <atomic>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "core/common/errors.h"

namespace ms {
namespace {

std::filesystem::path temporarySibling(const std::filesystem::path& path) {
  // Process id plus a counter keeps concurrent writers in one folder apart.
  static std::atomic<unsigned> counter{0};
  std::filesystem::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return temp;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write,
                         bool binary) {
  const std::filesystem::path temp = temporarySibling(path);
  try {
    {
      std::ofstream out(temp, binary ? std::ios::out | std::ios::binary | std::ios::trunc : std::ios::out | std::ios::trunc);
      if (!out) throw FileError(path, "cannot create a temporary file beside it for writing.");
      write(out);
      out.flush();
      if (!out) throw FileError(path, "writing failed (disk full or no permission?).");
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) throw FileError(path, "cannot replace the file: " + ec.message() + ".");
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
}

void writeTextFileAtomically(const std::filesystem::path& path, const std::string& text) {
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

std::string readWholeFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(path, "no such file.");
  if (std::filesystem::is_directory(path, ec)) throw FileError(path, "is a folder, not a file.");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot be opened for reading.");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw FileError(path, "reading failed.");
  return buffer.str();
}

}  // namespace ms
