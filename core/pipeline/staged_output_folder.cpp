#include "core/pipeline/staged_output_folder.h"

#include <system_error>

#include <unistd.h>

#include "core/common/errors.h"

namespace ms::pipeline {
namespace fs = std::filesystem;

namespace {

fs::path hiddenSibling(const fs::path& target, const std::string& tag) {
  return target.parent_path() / ("." + target.filename().string() + "." + tag + "-" + std::to_string(::getpid()));
}

bool isNonEmptyFolder(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && !fs::is_empty(path, ec);
}

}  // namespace

StagedOutputFolder::StagedOutputFolder(const fs::path& target, bool overwrite) : overwrite_(overwrite) {
  target_ = fs::absolute(target).lexically_normal();
  if (target_.filename().empty()) target_ = target_.parent_path();
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw InvalidInputError("The output " + target_.string() + " exists and is not a folder.");
  if (isNonEmptyFolder(target_) && !overwrite_)
    throw InvalidInputError("The output folder " + target_.string() +
                            " is not empty; choose another folder or allow replacing it.");
  staging_ = hiddenSibling(target_, "incomplete");
  fs::remove_all(staging_, ec);  // a leftover of an earlier crashed run with the same process id
  fs::create_directories(staging_, ec);
  if (ec) throw FileError(staging_, "cannot create the temporary output folder: " + ec.message() + ".");
}

StagedOutputFolder::~StagedOutputFolder() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedOutputFolder::commit() {
  std::error_code ec;
  fs::path previous;
  if (fs::exists(target_, ec)) {
    if (isNonEmptyFolder(target_)) {
      if (!overwrite_) throw InvalidInputError("The output folder " + target_.string() + " appeared while running.");
      previous = hiddenSibling(target_, "previous");
      fs::remove_all(previous, ec);
      fs::rename(target_, previous, ec);
    } else {
      fs::remove(target_, ec);
    }
    if (ec) throw FileError(target_, "cannot make room for the new output: " + ec.message() + ".");
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code ignored;
    if (!previous.empty()) fs::rename(previous, target_, ignored);
    throw FileError(target_, "cannot rename the finished output into place: " + ec.message() + ".");
  }
  committed_ = true;
  if (!previous.empty()) fs::remove_all(previous, ec);
}

}  // namespace ms::pipeline
