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
  // One read into a buffer of the file's size (a stream copy grows and copies it several times);
  // then whatever follows, should the file have grown or not report its size.
  std::string bytes;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > 0) {
    bytes.resize(static_cast<std::size_t>(size));
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (in) {
    std::ostringstream rest;
    rest << in.rdbuf();
    bytes += rest.str();
  }
  if (in.bad()) throw FileError(path, "reading failed.");
  return bytes;
}

}  // namespace ms
