// write_file_atomically: the content lands whole, and a failed write leaves nothing behind.

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "formulation/atomic_file.h"
#include "formulation/input_error.h"

namespace rescueplan {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder per test, removed afterwards.
class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() /
          ("rescueplan-" + std::string(info->name()) + "-" + std::to_string(static_cast<long>(::getpid())));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }

  fs::path dir;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(AtomicFile, ContentLandsAndNoTemporaryRemains) {
  using namespace std::string_literals;
  const std::string content = "line 1\nline 2 with \0 a NUL\n"s;
  write_file_atomically(dir / "out.json", content);
  EXPECT_EQ(slurp(dir / "out.json"), content);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
  write_file_atomically(dir / "out.json", "a much longer first version\n");
  write_file_atomically(dir / "out.json", "short\n");
  EXPECT_EQ(slurp(dir / "out.json"), "short\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, AStreamingWriterThatThrowsLeavesTheOldFileAndNoTemporary) {
  write_file_atomically(dir / "out.json", "old\n");
  EXPECT_THROW(write_file_atomically(dir / "out.json",
                                     [](std::ostream& out) {
                                       out << "half of the new ";
                                       throw std::runtime_error("the writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(slurp(dir / "out.json"), "old\n");
  EXPECT_EQ(entries(), 1u);
  write_file_atomically(dir / "out.json", [](std::ostream& out) { out << "new\n"; });
  EXPECT_EQ(slurp(dir / "out.json"), "new\n");
}

TEST_F(AtomicFile, MissingFolderThrowsNamingThePathAndLeavesNothing) {
  const fs::path target = dir / "no-such-folder" / "out.json";
  try {
    write_file_atomically(target, "content\n");
    FAIL() << "wrote into a folder that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(fs::exists(dir / "no-such-folder"));
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFile, TargetThatIsAFolderThrowsAndLeavesNoTemporary) {
  fs::create_directory(dir / "taken");
  EXPECT_THROW(write_file_atomically(dir / "taken", "content\n"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(dir / "taken"));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, ReadFileReturnsTheBytesAndRefusesFolders) {
  write_file_atomically(dir / "in.txt", "abc");
  EXPECT_EQ(read_file(dir / "in.txt"), "abc");
  EXPECT_THROW(read_file(dir), InputError);
  EXPECT_THROW(read_file(dir / "missing.txt"), InputError);
}

// A named pipe stands for any file that is not regular (a device such as /dev/zero or /dev/null would need
// a path outside the checkout, or root to make one): reading it could block or never end, and the rename
// would replace it.
TEST_F(AtomicFile, ReadRefusesAFileThatIsNotRegular) {
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  try {
    read_file(dir / "pipe");
    FAIL() << "read a pipe";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pipe: is not a regular file"), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFile, ReadRefusesAFileOverTheSizeLimit) {
  write_file_atomically(dir / "big.txt", std::string(11, 'x'));
  EXPECT_EQ(read_file(dir / "big.txt", 11), std::string(11, 'x'));
  try {
    read_file(dir / "big.txt", 10);
    FAIL() << "read past the limit";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.txt: is 11 bytes, larger than the 10 bytes limit"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(max_input_file_bytes, 256u << 20);
}

TEST_F(AtomicFile, WriteRefusesToReplaceAFileThatIsNotRegular) {
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  try {
    write_file_atomically(dir / "pipe", "content\n");
    FAIL() << "replaced a pipe";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pipe: exists and is not a regular file"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_fifo(dir / "pipe"));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, WriteRefusesAnEmptyPath) { EXPECT_THROW(write_file_atomically("", "content\n"), InputError); }

}  // namespace
}  // namespace rescueplan
