#pragma once
// Small pieces every CLI command shares: argument parsing, progress on stderr, exit codes.
#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"

namespace ms::cli {

// Exit codes shared by all commands.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the input was read but the job could not be done (e.g. not genus 0)
constexpr int kExitUsage = 2;    // bad arguments or unreadable input
constexpr int kExitPartial = 3;  // the output was written but leaves out some inputs (listed in the report)

class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Parses "--flag", "--key value" and positional arguments. Unknown options are a UsageError.
class Arguments {
public:
  // flags: options without a value; valued: options that take one value.
  Arguments(const std::vector<std::string>& args, const std::vector<std::string>& flags,
            const std::vector<std::string>& valued);

  bool has(const std::string& option) const;
  std::optional<std::string> value(const std::string& option) const;
  std::string required(const std::string& option) const;
  double number(const std::string& option, double fallback) const;
  long integer(const std::string& option, long fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

// Prints "stage ... 42%" lines to stderr, at most one per percent and stage; cancels on SIGINT.
Progress stderrProgress(bool quiet = false);

}  // namespace ms::cli
