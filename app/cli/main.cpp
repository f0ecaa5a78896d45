// morphosphere-cli: dispatches to one command; catches every core error at this edge.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "core/common/errors.h"
#include "core/common/version.h"
#include "core/runtime_tuning/runtime_tuning.h"

namespace {

struct Command {
  const char* name;
  const char* usage;
  int (*run)(const ms::cli::Args&);
};

// Keep in the order of the pipeline.
const Command kCommands[] = {
    {"sample", "sample --out DIR                 write the bundled synthetic sample project", ms::cli::runSample},
    {"check", "check [--json] [--self-intersections] FILE...   topology and validity report", ms::cli::runCheck},
    {"repair", "repair IN --out OUT [options]    explicit, reported repairs", ms::cli::runRepair},
    {"prepare", "prepare INPUT --out OUTPUT.ply [--target-vertices N] [--edge-length L] [--threshold T | --label K]", ms::cli::runPrepare},
    {"map", "map MESH --out SPHERE.ply [--report REPORT.json]   spherical conformal map", ms::cli::runMap},
    {"run", "run PROJECT.json --out DIR [--skip-invalid]   consistent parameterization + remeshes of a sample", ms::cli::runRun},
};

void printUsage(std::FILE* out) {
  std::fprintf(out, "usage: morphosphere-cli COMMAND [ARGS]\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %s\n", c.usage);
  std::fprintf(out, "\nRun 'morphosphere-cli COMMAND --help' for a command's options; --version prints the version.\n");
}

}  // namespace

int main(int argc, char** argv) {
  ms::applyRuntimeTuning();  // before the input is read: OpenBLAS's idle pool stops spinning
  if (argc < 2) {
    printUsage(stderr);
    return ms::cli::kExitUsage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(stdout);
    return ms::cli::kExitOk;
  }
  if (name == "--version" || name == "version") {
    std::printf("morphosphere-cli %s\n", ms::kVersion);
    return ms::cli::kExitOk;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const Command& c : kCommands) {
    if (name != c.name) continue;
    try {
      return c.run(args);
    } catch (const ms::cli::UsageError& e) {
      std::fprintf(stderr, "morphosphere-cli %s: %s\nusage: morphosphere-cli %s\n", c.name, e.what(), c.usage);
      return ms::cli::kExitUsage;
    } catch (const ms::CancelledError& e) {
      std::fprintf(stderr, "morphosphere-cli %s: %s\n", c.name, e.what());
      return ms::cli::kExitFailure;
    } catch (const ms::FileError& e) {
      std::fprintf(stderr, "morphosphere-cli %s: error: %s\n", c.name, e.what());
      return ms::cli::kExitUsage;
    } catch (const ms::ParseError& e) {
      std::fprintf(stderr, "morphosphere-cli %s: error: %s\n", c.name, e.what());
      return ms::cli::kExitUsage;
    } catch (const ms::Error& e) {
      std::fprintf(stderr, "morphosphere-cli %s: error: %s\n", c.name, e.what());
      return ms::cli::kExitFailure;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "morphosphere-cli %s: error: out of memory.\n", c.name);
      return ms::cli::kExitFailure;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "morphosphere-cli %s: internal error: %s\n", c.name, e.what());
      return ms::cli::kExitFailure;
    }
  }
  std::fprintf(stderr, "morphosphere-cli: unknown command '%s'.\n\n", name.c_str());
  printUsage(stderr);
  return ms::cli::kExitUsage;
}
