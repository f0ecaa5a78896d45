#include "app/cli/cli_support.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <memory>
#include <mutex>

namespace ms::cli {
namespace {

std::atomic<bool> g_interrupted{false};  // the CLI's one piece of process state: Ctrl-C cancels

extern "C" void onInterrupt(int) { g_interrupted.store(true); }

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

}  // namespace

Arguments::Arguments(const std::vector<std::string>& args, const std::vector<std::string>& flags,
                     const std::vector<std::string>& valued) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      std::string name = arg;
      std::optional<std::string> inlineValue;
      if (const size_t eq = arg.find('='); eq != std::string::npos) {
        name = arg.substr(0, eq);
        inlineValue = arg.substr(eq + 1);
      }
      if (contains(flags, name)) {
        if (inlineValue) throw UsageError("option " + name + " takes no value.");
        values_[name] = "";
      } else if (contains(valued, name)) {
        if (inlineValue) {
          values_[name] = *inlineValue;
        } else {
          if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value.");
          values_[name] = args[++i];
        }
      } else {
        throw UsageError("unknown option " + name + ".");
      }
    } else {
      positional_.push_back(arg);
    }
  }
}

bool Arguments::has(const std::string& option) const { return values_.count(option) > 0; }

std::optional<std::string> Arguments::value(const std::string& option) const {
  auto it = values_.find(option);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Arguments::required(const std::string& option) const {
  auto v = value(option);
  if (!v) throw UsageError("option " + option + " is required.");
  return *v;
}

double Arguments::number(const std::string& option, double fallback) const {
  auto v = value(option);
  if (!v) return fallback;
  try {
    size_t used = 0;
    const double x = std::stod(*v, &used);
    if (used != v->size()) throw std::invalid_argument("trailing characters");
    return x;
  } catch (const std::exception&) {
    throw UsageError("option " + option + " needs a number, not '" + *v + "'.");
  }
}

long Arguments::integer(const std::string& option, long fallback) const {
  auto v = value(option);
  if (!v) return fallback;
  try {
    size_t used = 0;
    const long x = std::stol(*v, &used);
    if (used != v->size()) throw std::invalid_argument("trailing characters");
    return x;
  } catch (const std::exception&) {
    throw UsageError("option " + option + " needs a whole number, not '" + *v + "'.");
  }
}

Progress stderrProgress(bool quiet) {
  std::signal(SIGINT, onInterrupt);
  if (quiet) return Progress(nullptr, &g_interrupted);
  struct State {
    std::mutex mutex;
    std::string stage;
    int percent = -1;
  };
  auto state = std::make_shared<State>();
  return Progress(
      [state](double fraction, const std::string& stage) {
        const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
        std::lock_guard<std::mutex> lock(state->mutex);
        if (stage == state->stage && percent == state->percent) return;
        state->stage = stage;
        state->percent = percent;
        std::fprintf(stderr, "%3d%%  %s\n", percent, stage.c_str());
      },
      &g_interrupted);
}

}  // namespace ms::cli
