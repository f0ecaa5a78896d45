// morphosphere-cli and its VTK formats module (app/cli/vtk_formats.h): the CLI links no VTK library,
// loads the module only for .vtp / .vtk / volumes, reads those files through it exactly as before,
// and reports a missing or broken module as a file error naming the file, the module and the reason.
#include <elf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli_check/cli_runner.h"
#include "tests/topology/test_meshes.h"

namespace ms {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::quoted;
using testing::runCli;
using testing::runProgramWithStderr;

const std::string kCli = MORPHOSPHERE_CLI_FILE;
const std::string kModule = MORPHOSPHERE_VTK_FORMATS_MODULE_FILE;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The DT_NEEDED entries of a 64-bit ELF file, read from its SHT_DYNAMIC section and the string table
// that section links to (what `readelf -d FILE | grep NEEDED` lists).
std::vector<std::string> neededLibraries(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> needed;
  Elf64_Ehdr header{};
  EXPECT_GE(bytes.size(), sizeof header) << file;
  if (bytes.size() < sizeof header) return needed;
  std::memcpy(&header, bytes.data(), sizeof header);
  EXPECT_EQ(std::memcmp(header.e_ident, ELFMAG, SELFMAG), 0) << file << " is not an ELF file";
  EXPECT_EQ(header.e_ident[EI_CLASS], ELFCLASS64) << file;
  if (header.e_shentsize != sizeof(Elf64_Shdr) || header.e_shoff + header.e_shnum * sizeof(Elf64_Shdr) > bytes.size()) {
    ADD_FAILURE() << file << ": section header table out of range";
    return needed;
  }
  auto section = [&](std::size_t index) {
    Elf64_Shdr s{};
    std::memcpy(&s, bytes.data() + header.e_shoff + index * sizeof s, sizeof s);
    return s;
  };
  int dynamicSections = 0;
  for (std::size_t i = 0; i < header.e_shnum; ++i) {
    const Elf64_Shdr dynamic = section(i);
    if (dynamic.sh_type != SHT_DYNAMIC) continue;
    ++dynamicSections;
    const Elf64_Shdr strings = section(dynamic.sh_link);
    EXPECT_LE(dynamic.sh_offset + dynamic.sh_size, bytes.size());
    EXPECT_LE(strings.sh_offset + strings.sh_size, bytes.size());
    for (std::size_t offset = 0; offset + sizeof(Elf64_Dyn) <= dynamic.sh_size; offset += sizeof(Elf64_Dyn)) {
      Elf64_Dyn entry{};
      std::memcpy(&entry, bytes.data() + dynamic.sh_offset + offset, sizeof entry);
      if (entry.d_tag == DT_NULL) break;
      if (entry.d_tag != DT_NEEDED) continue;
      EXPECT_LT(entry.d_un.d_val, strings.sh_size);
      if (entry.d_un.d_val >= strings.sh_size) continue;
      const char* name = bytes.data() + strings.sh_offset + entry.d_un.d_val;
      needed.emplace_back(name, strnlen(name, strings.sh_size - entry.d_un.d_val));
    }
  }
  EXPECT_EQ(dynamicSections, 1) << file;
  return needed;
}

bool anyVtk(const std::vector<std::string>& libraries) {
  return std::any_of(libraries.begin(), libraries.end(), [](const std::string& l) { return l.rfind("libvtk", 0) == 0; });
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += i + " ";
  return s;
}

// VTK XML PolyData, ASCII, written by hand so that the test needs no VTK itself.
void writeAsciiVtp(const fs::path& path, const TriangleMesh& mesh) {
  std::ofstream out(path);
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n<Piece NumberOfPoints=\"" << mesh.vertexCount() << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
      << "NumberOfStrips=\"0\" NumberOfPolys=\"" << mesh.triangleCount() << "\">\n"
      << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& v : mesh.vertices) out << v.x() << " " << v.y() << " " << v.z() << "\n";
  out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const Triangle& t : mesh.triangles) out << t[0] << " " << t[1] << " " << t[2] << "\n";
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (int f = 1; f <= mesh.triangleCount(); ++f) out << 3 * f << "\n";
  out << "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

// Legacy ASCII VTK: the unit cube as six outward quads, plus one line cell.
void writeLegacyCube(const fs::path& path) {
  std::ofstream(path) << "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET POLYDATA\nPOINTS 8 double\n"
                         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                         "POLYGONS 6 30\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 0 4 7 3\n4 1 2 6 5\n"
                         "LINES 1 3\n2 0 6\n";
}

// MetaImage with the voxels inline: a binary ball of radius 5 voxels in a 16^3 grid of 0.5 mm voxels.
void writeBallVolume(const fs::path& path) {
  std::ofstream out(path, std::ios::binary);
  out << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
         "DimSize = 16 16 16\nElementSpacing = 0.5 0.5 0.5\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        const double r = std::sqrt((x - 7.5) * (x - 7.5) + (y - 7.5) * (y - 7.5) + (z - 7.5) * (z - 7.5));
        out.put(r < 5.0 ? static_cast<char>(1) : static_cast<char>(0));
      }
}

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A copy of the CLI in <folder>/bin, so that it looks for its module in <folder>/lib.
fs::path copiedCli(const fs::path& folder) {
  fs::create_directories(folder / "bin");
  const fs::path copy = folder / "bin" / "morphosphere-cli";
  fs::copy_file(kCli, copy, fs::copy_options::overwrite_existing);
  return copy;
}

TEST(CliVtkFormats, CliLinksNoVtkLibraryButTheModuleDoes) {
  const std::vector<std::string> cli = neededLibraries(kCli);
  // The parse works: the C library is always needed.
  EXPECT_TRUE(std::find(cli.begin(), cli.end(), "libc.so.6") != cli.end()) << joined(cli);
  EXPECT_FALSE(anyVtk(cli)) << "morphosphere-cli needs " << joined(cli);
  // The check can see a VTK dependency: the module has them.
  const std::vector<std::string> module = neededLibraries(kModule);
  EXPECT_TRUE(anyVtk(module)) << joined(module);
  EXPECT_EQ(fs::path(kModule).parent_path(), (fs::path(kCli).parent_path() / ".." / "lib").lexically_normal());
}

TEST(CliVtkFormats, VtkIsLoadedOnlyForAVtkFormat) {
  const fs::path folder = testing::scratchFolder("vtk_lazy");
  const TriangleMesh sphere = testing::icosphere(2);
  testing::writeOff(folder / "sphere.off", sphere);
  writeAsciiVtp(folder / "sphere.vtp", sphere);
  const std::string moduleName = fs::path(kModule).filename().string();
  // LD_DEBUG=files makes the dynamic loader list every object it loads on stderr.
  const auto off = runProgramWithStderr(kCli, "check " + quoted((folder / "sphere.off").string()), "LD_DEBUG=files");
  EXPECT_EQ(off.exitCode, 0) << off.output;
  EXPECT_TRUE(contains(off.output, "file=")) << "LD_DEBUG gave no loader trace: " << off.output;
  EXPECT_FALSE(contains(off.output, "libvtk")) << off.output;
  EXPECT_FALSE(contains(off.output, moduleName)) << off.output;
  const auto vtp = runProgramWithStderr(kCli, "check " + quoted((folder / "sphere.vtp").string()), "LD_DEBUG=files");
  EXPECT_EQ(vtp.exitCode, 0) << vtp.output;
  EXPECT_TRUE(contains(vtp.output, moduleName)) << vtp.output;
  EXPECT_TRUE(contains(vtp.output, "libvtk")) << vtp.output;
}

TEST(CliVtkFormats, CheckReadsAVtpFile) {
  const fs::path folder = testing::scratchFolder("vtp_check");
  writeAsciiVtp(folder / "sphere.vtp", testing::icosphere(3));
  const auto run = runCli("check --json " + quoted((folder / "sphere.vtp").string()));
  EXPECT_EQ(run.exitCode, 0) << run.output;
  const json r = json::parse(run.output)[0];
  EXPECT_EQ(r["vertices"], 642);
  EXPECT_EQ(r["faces"], 1280);
  EXPECT_EQ(r["valid_genus0"], true);
  EXPECT_EQ(r["outward_oriented"], true);
  EXPECT_TRUE(r["read_notes"].empty()) << r.dump();
}

TEST(CliVtkFormats, CheckReadsALegacyVtkFileWithItsNotes) {
  const fs::path folder = testing::scratchFolder("vtk_check");
  writeLegacyCube(folder / "cube.vtk");
  const auto run = runCli("check --json " + quoted((folder / "cube.vtk").string()));
  EXPECT_EQ(run.exitCode, 0) << run.output;
  const json r = json::parse(run.output)[0];
  EXPECT_EQ(r["vertices"], 8);
  EXPECT_EQ(r["faces"], 12);
  EXPECT_EQ(r["valid_genus0"], true);
  EXPECT_EQ(r["outward_oriented"], true);
  EXPECT_EQ(r["triangulated_polygons"], 6);
  EXPECT_EQ(r["read_notes"], json({"Ignored 1 line cells.", "Triangulated 6 polygons."}));
}

TEST(CliVtkFormats, MapOfAVtpIsTheMapOfTheSameMeshAsOff) {
  const fs::path folder = testing::scratchFolder("vtp_map");
  const TriangleMesh sphere = testing::icosphere(2, 1.5, Vec3(0.25, -0.5, 1.0 / 3.0));
  testing::writeOff(folder / "sphere.off", sphere);
  writeAsciiVtp(folder / "sphere.vtp", sphere);
  const auto fromOff = runCli("map --quiet " + quoted((folder / "sphere.off").string()) + " --out " +
                              quoted((folder / "from_off.ply").string()));
  const auto fromVtp = runCli("map --quiet " + quoted((folder / "sphere.vtp").string()) + " --out " +
                              quoted((folder / "from_vtp.ply").string()));
  ASSERT_EQ(fromOff.exitCode, 0) << fromOff.output;
  ASSERT_EQ(fromVtp.exitCode, 0) << fromVtp.output;
  const std::string offBytes = fileBytes(folder / "from_off.ply");
  EXPECT_FALSE(offBytes.empty());
  EXPECT_TRUE(offBytes == fileBytes(folder / "from_vtp.ply")) << "the two spheres differ";
}

TEST(CliVtkFormats, PrepareReadsAMetaImageVolume) {
  const fs::path folder = testing::scratchFolder("volume_prepare");
  writeBallVolume(folder / "ball.mha");
  const auto run = runCli("prepare --quiet " + quoted((folder / "ball.mha").string()) + " --out " +
                          quoted((folder / "ball.ply").string()) + " --report " + quoted((folder / "report.json").string()));
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(contains(run.output, "MetaImage volume 16 x 16 x 16 voxels, spacing 0.5 0.5 0.5, values 0 to 1")) << run.output;
  const json report = json::parse(fileBytes(folder / "report.json"));
  EXPECT_EQ(report["volume"]["format"], "MetaImage");
  EXPECT_EQ(report["volume"]["dimensions"], json({16, 16, 16}));
  EXPECT_EQ(report["volume"]["isoValue"], 0.5);
  EXPECT_EQ(report["volume"]["thresholdGuessed"], true);
  EXPECT_EQ(report["valid"], true);
  // What was written checks as one closed genus-0 surface, read back by the CLI itself.
  const auto check = runCli("check --json " + quoted((folder / "ball.ply").string()));
  EXPECT_EQ(check.exitCode, 0) << check.output;
  EXPECT_EQ(json::parse(check.output)[0]["valid_genus0"], true);
}

TEST(CliVtkFormats, MissingModuleIsAFileErrorNamingTheFileTheModuleAndTheReason) {
  const fs::path folder = testing::scratchFolder("vtk_missing_module");
  const fs::path cli = copiedCli(folder);
  const TriangleMesh sphere = testing::icosphere(1);
  writeAsciiVtp(folder / "sphere.vtp", sphere);
  testing::writeOff(folder / "sphere.off", sphere);
  writeBallVolume(folder / "ball.mha");
  const std::string module = (folder / "lib" / fs::path(kModule).filename()).string();
  for (const std::string& arguments :
       {"check " + quoted((folder / "sphere.vtp").string()),
        "map " + quoted((folder / "sphere.vtp").string()) + " --out " + quoted((folder / "out.ply").string()),
        "prepare " + quoted((folder / "ball.mha").string()) + " --out " + quoted((folder / "out.ply").string())}) {
    const auto run = runProgramWithStderr(cli.string(), arguments);
    EXPECT_EQ(run.exitCode, 2) << arguments << "\n" << run.output;
    const std::string file = contains(arguments, "ball.mha") ? "ball.mha" : "sphere.vtp";
    EXPECT_TRUE(contains(run.output, (folder / file).string() + ": reading this format needs")) << run.output;
    EXPECT_TRUE(contains(run.output, "'" + module + "'")) << run.output;
    EXPECT_TRUE(contains(run.output, "cannot open shared object file")) << run.output;  // dlerror()
  }
  EXPECT_FALSE(fs::exists(folder / "out.ply"));
  // Every other format is read without the module.
  const auto off = runProgramWithStderr(cli.string(), "check " + quoted((folder / "sphere.off").string()));
  EXPECT_EQ(off.exitCode, 0) << off.output;
}

TEST(CliVtkFormats, ABrokenModuleIsAFileErrorWithTheLoadersReason) {
  const fs::path folder = testing::scratchFolder("vtk_broken_module");
  const fs::path cli = copiedCli(folder);
  fs::create_directories(folder / "lib");
  const fs::path module = folder / "lib" / fs::path(kModule).filename();
  std::ofstream(module) << std::string(4096, 'x');  // not an ELF file
  writeAsciiVtp(folder / "sphere.vtp", testing::icosphere(1));
  const auto run = runProgramWithStderr(cli.string(), "check " + quoted((folder / "sphere.vtp").string()));
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_TRUE(contains(run.output, (folder / "sphere.vtp").string() + ": reading this format needs")) << run.output;
  EXPECT_TRUE(contains(run.output, "'" + module.string() + "', which could not be loaded: dlopen failed: ")) << run.output;
  EXPECT_TRUE(contains(run.output, "invalid ELF header")) << run.output;
}

}  // namespace
}  // namespace ms
