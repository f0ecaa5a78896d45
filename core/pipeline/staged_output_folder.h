#pragma once
// An output folder that appears only when complete: everything is written into a hidden sibling
// ".<name>.incomplete-<pid>" which commit() renames to the final name. Destroying an uncommitted
// folder removes the staging folder, so a failed or cancelled run leaves nothing that looks finished.
#include <filesystem>

namespace ms::pipeline {

class StagedOutputFolder {
public:
  // Throws InvalidInputError when `target` exists and is a non-empty folder (unless `overwrite`) or a
  // file, FileError when the staging folder cannot be created.
  StagedOutputFolder(const std::filesystem::path& target, bool overwrite);
  ~StagedOutputFolder();
  StagedOutputFolder(const StagedOutputFolder&) = delete;
  StagedOutputFolder& operator=(const StagedOutputFolder&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  // Moves the staging folder to the target (replacing a previous one when overwrite was allowed).
  void commit();

private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool overwrite_ = false;
  bool committed_ = false;
};

}  // namespace ms::pipeline
