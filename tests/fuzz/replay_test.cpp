// Replays every corpus and crasher file of the fuzz targets through the same reader dispatch the
// targets use (fuzz_readers.h): each must parse into a result that keeps the reader's guarantees or
// fail with a typed ms::Error naming the file. Crashers are the inputs that once broke a reader.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/fuzz/fuzz_readers.h"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesIn(const fs::path& folder) {
  std::vector<fs::path> files;
  if (!fs::is_directory(folder)) return files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Returns how many inputs parsed. `mustFail`: a crasher is refused with a typed error unless its
// name starts with "valid_" (an input that once crashed a reader but is a legitimate file).
int replay(ms::fuzz::Reader reader, const std::vector<fs::path>& files, bool mustFail) {
  int parsed = 0;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const ms::fuzz::Outcome outcome = ms::fuzz::readInput(reader, bytesOf(file), file.string());
    EXPECT_EQ(outcome.violation, "");
    EXPECT_TRUE(outcome.parsed || !outcome.errorMessages.empty());
    if (mustFail && file.filename().string().rfind("valid_", 0) != 0) {
      EXPECT_FALSE(outcome.parsed) << "a crasher must be refused with a typed error";
    }
    for (const std::string& message : outcome.errorMessages) {
      EXPECT_FALSE(message.empty());
      EXPECT_NE(message.find(file.string()), std::string::npos) << "the message does not name the file: " << message;
    }
    parsed += outcome.parsed ? 1 : 0;
  }
  return parsed;
}

class FuzzReplay : public ::testing::TestWithParam<ms::fuzz::ReaderTarget> {};

TEST_P(FuzzReplay, CorpusParsesOrFailsWithATypedError) {
  const fs::path folder = fs::path(MORPHOSPHERE_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / GetParam().name;
  const std::vector<fs::path> files = filesIn(folder);
  ASSERT_FALSE(files.empty()) << "no corpus in " << folder;
  // The seeds are valid files, so some of the corpus must parse: the happy path stays covered.
  EXPECT_GT(replay(GetParam().reader, files, false), 0) << folder;
}

TEST_P(FuzzReplay, CrashersFailWithATypedError) {
  const fs::path folder = fs::path(MORPHOSPHERE_SOURCE_DIR) / "tests" / "fuzz" / "crashers" / GetParam().name;
  replay(GetParam().reader, filesIn(folder), true);  // an empty folder is fine: nothing was found there
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(ms::fuzz::kReaderTargets),
                         [](const ::testing::TestParamInfo<ms::fuzz::ReaderTarget>& param) {
                           return std::string(param.param.name);
                         });

}  // namespace
