#pragma once
// One function per CLI command; each lives in its own <name>_command.cpp.
#include <string>
#include <vector>

namespace ms::cli {

using Args = std::vector<std::string>;

int runCheck(const Args& args);
int runRepair(const Args& args);
int runSample(const Args& args);
int runMap(const Args& args);
int runPrepare(const Args& args);
int runRun(const Args& args);
int runRender(const Args& args);

}  // namespace ms::cli
