// morphosphere-cli sample: writes the bundled synthetic sample project into a new or empty folder.
#include <cstdio>
#include <string>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "core/sample/sample_project.h"

namespace ms::cli {
namespace {

constexpr const char* kUsage =
    "usage: morphosphere-cli sample --out DIR [--per-group N] [--mesh-level L] [--quiet]\n"
    "\n"
    "Writes a small synthetic project: 4 + 4 braincase-like closed surfaces (groups A and B, binary\n"
    "PLY, 10,242 vertices each), 7 landmarks per specimen, and DIR/project.json. DIR must be new or\n"
    "empty. The output is identical on every run.\n"
    "  --out DIR         the folder to create\n"
    "  --per-group N     specimens per group (default 4)\n"
    "  --mesh-level L    icosphere level of the surfaces, 3..7 (default 5: 10,242 vertices; 6: 40,962)\n"
    "  --quiet           no progress on stderr\n";

}  // namespace

int runSample(const Args& args) {
  const Arguments arguments(args, {"--help", "--quiet"}, {"--out", "--per-group", "--mesh-level"});
  if (arguments.has("--help")) {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  if (!arguments.positional().empty()) throw UsageError("unexpected argument '" + arguments.positional().front() + "'.");
  const std::string out = arguments.required("--out");
  SampleOptions options;
  options.specimensPerGroup = static_cast<int>(arguments.integer("--per-group", options.specimensPerGroup));
  options.meshLevel = static_cast<int>(arguments.integer("--mesh-level", options.meshLevel));
  if (options.specimensPerGroup < 1 || options.specimensPerGroup > 99) throw UsageError("--per-group needs 1 to 99.");
  if (options.meshLevel < 3 || options.meshLevel > 7) throw UsageError("--mesh-level needs 3 to 7.");
  const SampleResult result = writeSampleProject(out, options, stderrProgress(arguments.has("--quiet")));
  std::printf("Wrote the sample project %s (%zu specimens).\n", result.projectFile.string().c_str(),
              result.meshes.size());
  return kExitOk;
}

}  // namespace ms::cli
