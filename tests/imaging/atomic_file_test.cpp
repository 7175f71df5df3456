#include "imaging/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "scratch_directory.h"

namespace candela {
namespace {

using test::ScratchDirectory;

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(imaging_AtomicFile, WritesThroughATemporaryInTheSameDirectory) {
  ScratchDirectory dir;
  std::filesystem::path seen;
  write_file_atomically(dir / "a.txt", "text", [&](const std::filesystem::path& temp) {
    seen = temp;
    EXPECT_EQ(temp.parent_path(), dir.path());
    EXPECT_NE(temp.filename(), "a.txt");
    EXPECT_TRUE(std::filesystem::exists(temp));
    EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));  // nothing under the final name yet
    std::ofstream(temp) << "hello";
  });
  EXPECT_EQ(contents(dir / "a.txt"), "hello");
  EXPECT_FALSE(std::filesystem::exists(seen));
  // Permissions as for any new file (umask applied), not a private temporary's 0600.
  std::ofstream(dir / "plain.txt") << "x";
  EXPECT_EQ(std::filesystem::status(dir / "a.txt").permissions(),
            std::filesystem::status(dir / "plain.txt").permissions());
  std::filesystem::remove(dir / "plain.txt");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
}

TEST(imaging_AtomicFile, AFailingWriterLeavesTheOldFileAndNoTemporary) {
  ScratchDirectory dir;
  std::ofstream(dir / "a.txt") << "old";
  try {
    write_file_atomically(dir / "a.txt", "text", [](const std::filesystem::path& temp) {
      std::ofstream(temp) << "half";
      throw std::runtime_error("disk on fire");
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find((dir / "a.txt").string()), std::string::npos) << message;
    EXPECT_NE(message.find("disk on fire"), std::string::npos) << message;
  }
  EXPECT_EQ(contents(dir / "a.txt"), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.txt"});
}

TEST(imaging_AtomicFile, ReportsAMissingDirectory) {
  ScratchDirectory dir;
  const auto path = dir / "no" / "such" / "file.txt";
  bool called = false;
  EXPECT_THROW(write_file_atomically(path, "text", [&](const std::filesystem::path&) { called = true; }),
               std::runtime_error);
  EXPECT_FALSE(called);
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace candela
