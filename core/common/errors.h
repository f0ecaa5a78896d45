#pragma once
// Typed errors of the core. Library code throws these; the app catches them at its edge and
// shows the message. Messages are complete sentences that name the file and the element.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace ms {

// Base of every error the core raises on purpose.
class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// A file could not be opened, read or written.
class FileError : public Error {
public:
  FileError(const std::filesystem::path& file, const std::string& what);
  const std::filesystem::path& file() const { return file_; }

private:
  std::filesystem::path file_;
};

// A file was read but its content is malformed. `location` is e.g. "line 12" or "face 3041".
class ParseError : public Error {
public:
  ParseError(const std::filesystem::path& file, const std::string& location, const std::string& what);
  const std::filesystem::path& file() const { return file_; }
  const std::string& location() const { return location_; }

private:
  std::filesystem::path file_;
  std::string location_;
};

// The input is well-formed but not usable for the operation (e.g. a mesh that is not genus 0).
class InvalidInputError : public Error {
public:
  using Error::Error;
};

// A numerical method did not reach its tolerance.
class NumericalError : public Error {
public:
  using Error::Error;
};

// The user cancelled a long operation.
class CancelledError : public Error {
public:
  CancelledError() : Error("The operation was cancelled.") {}
};

}  // namespace ms
