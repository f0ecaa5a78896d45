#pragma once
// Runs the built morphosphere-cli and writes the mesh files it reads, for the CLI tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/mesh/triangle_mesh.h"

namespace ms::testing {

struct CliResult {
  int exitCode = -1;
  std::string output;  // stdout only
};

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a shell command line; its stdout (and whatever the line redirects there) in `output`.
inline CliResult runShell(const std::string& command) {
  CliResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline CliResult runCli(const std::string& arguments) {
  return runShell(quoted(MORPHOSPHERE_BINARY_DIR "/bin/morphosphere-cli") + " " + arguments + " 2>/dev/null");
}

// Runs `program` with `arguments` (already quoted), stdout and stderr together in `output`.
// `environment` (e.g. "LD_DEBUG=files") is set for the program only.
inline CliResult runProgramWithStderr(const std::string& program, const std::string& arguments,
                                      const std::string& environment = "") {
  return runShell((environment.empty() ? "" : "env " + environment + " ") + quoted(program) + " " + arguments + " 2>&1");
}

// A fresh folder in the build tree for one test's files.
inline std::filesystem::path scratchFolder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(MORPHOSPHERE_BINARY_DIR) / "tests" / "cli_check" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

// Plain ASCII OFF, written here so these tests do not depend on the writers under test elsewhere.
inline void writeOff(const std::filesystem::path& path, const TriangleMesh& mesh) {
  std::ofstream out(path);
  out.precision(17);
  out << "OFF\n" << mesh.vertexCount() << " " << mesh.triangleCount() << " 0\n";
  for (const Vec3& v : mesh.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const Triangle& t : mesh.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

// Binary STL: every triangle with its own three corners, as STL files store them.
inline void writeBinaryStl(const std::filesystem::path& path, const TriangleMesh& mesh) {
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const uint32_t count = static_cast<uint32_t>(mesh.triangleCount());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const Triangle& t : mesh.triangles) {
    float values[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      for (int d = 0; d < 3; ++d) values[3 + 3 * k + d] = static_cast<float>(mesh.vertices[t[k]][d]);
    }
    out.write(reinterpret_cast<const char*>(values), sizeof values);
    const uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
}

}  // namespace ms::testing
