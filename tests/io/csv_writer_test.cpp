// The crash-safe time series: rows go into a memory-mapped file without a
// system call each, a SIGKILL at any moment loses no complete row, the file
// closes (and flushes) to its exact length, rows longer than a chunk and rows
// across chunk boundaries read back exactly, a full file system is an error
// naming the path, and the readers' repair keeps the complete rows only.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <fstream>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "asvsim/core/format.hpp"
#include "asvsim/io/mapped_file.hpp"
#include "asvsim/io/recorder.hpp"
#include "support/process_support.hpp"

namespace {

namespace fs = std::filesystem;
using asvsim::CsvTimeseriesWriter;
using asvsim::MappedAppendFile;
using asvsim::Sample;
using asvsim::testing::slurp;

fs::path freshDir(const std::string& name) { return asvsim::testing::freshTestDir("csv_writer_test", name); }

// the i-th sample of a made-up run: every column differs, some numbers are long
Sample sampleAt(std::uint64_t i) {
  Sample s;
  const double k = static_cast<double>(i);
  s.t_s = k * 0.05;
  s.x_m = k / 3.0;
  s.y_m = -k * 1e-7;
  s.lat_deg = 43.55 + k * 1e-9;
  s.lon_deg = 10.28 - k * 1e-9;
  s.heading_deg = std::fmod(k * 0.7, 360.0);
  s.course_deg = 359.999999999;
  s.sog_mps = 1.0 / (k + 1.0);
  s.u_mps = std::sqrt(k);
  s.v_mps = -0.0;
  s.r_dps = 1e-300 * k;
  s.rdot_dps2 = 5e-324;
  s.nl_rpm = 600.0;
  s.nr_rpm = 1e22;
  s.rudder_deg = -k;
  s.wave_length_m = 100000.0;
  return s;
}

// the text of that row as the writer must make it: formatNumber of each value
std::string rowAt(std::uint64_t i) {
  const std::vector<double> v = asvsim::sampleValues(sampleAt(i));
  std::string row;
  for (std::size_t c = 0; c < v.size(); ++c) {
    if (c) row += ',';
    row += asvsim::formatNumber(v[c]);
  }
  return row + "\n";
}

std::string header() {
  std::string h;
  for (const std::string& c : asvsim::sampleColumns()) h += (h.empty() ? "" : ",") + c;
  return h + "\n";
}

std::string expectedFile(std::uint64_t rows) {
  std::string text = header();
  for (std::uint64_t i = 0; i < rows; ++i) text += rowAt(i);
  return text;
}

TEST(CompleteLines, CutsZeroPaddingAndALastLineCutShort) {
  EXPECT_EQ(asvsim::completeLines("a,b\n1,2\n"), "a,b\n1,2\n");
  EXPECT_EQ(asvsim::completeLines("a,b\n1,2\n3,"), "a,b\n1,2\n");
  EXPECT_EQ(asvsim::completeLines(std::string("a,b\n1,2\n\0\0\0\0", 12)), "a,b\n1,2\n");
  EXPECT_EQ(asvsim::completeLines(std::string("a,b\n1,2\n3,4\0\0", 13)), "a,b\n1,2\n");
  // a newline in the padding is not a row (a reader stops at the first zero byte)
  EXPECT_EQ(asvsim::completeLines(std::string("a,b\n1,\0\0\n", 9)), "a,b\n");
  EXPECT_EQ(asvsim::completeLines(std::string("\0\0", 2)), "");
  EXPECT_EQ(asvsim::completeLines("a,b"), "");
  EXPECT_EQ(asvsim::completeLines(""), "");
}

TEST(CsvTimeseriesWriter, ClosesToItsExactLengthWithEveryRowAsFormatted) {
  const fs::path dir = freshDir("exact");
  const fs::path p = dir / "ts.csv";
  {
    CsvTimeseriesWriter w(p.string());
    for (std::uint64_t i = 0; i < 1000; ++i) w.write(sampleAt(i));
    // while open the file is grown ahead of the rows (zero padding)
    EXPECT_GT(fs::file_size(p), expectedFile(1000).size());
  }
  EXPECT_EQ(fs::file_size(p), expectedFile(1000).size());
  EXPECT_EQ(slurp(p), expectedFile(1000));

  // close() does the same and later writes are refused naming the file
  CsvTimeseriesWriter w(p.string());
  w.write(sampleAt(0));
  w.close();
  EXPECT_EQ(slurp(p), expectedFile(1));
  try {
    w.write(sampleAt(1));
    FAIL() << "a write after close was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  w.close();  // idempotent
  EXPECT_EQ(slurp(p), expectedFile(1));
}

TEST(CsvTimeseriesWriter, FlushCutsThePaddingAndTheRunGoesOn) {
  const fs::path dir = freshDir("flush");
  const fs::path p = dir / "ts.csv";
  CsvTimeseriesWriter w(p.string(), 4096);
  for (std::uint64_t i = 0; i < 10; ++i) w.write(sampleAt(i));
  w.flush();
  EXPECT_EQ(slurp(p), expectedFile(10));
  w.flush();  // twice: nothing to cut
  EXPECT_EQ(slurp(p), expectedFile(10));
  for (std::uint64_t i = 10; i < 300; ++i) w.write(sampleAt(i));
  w.flush();
  EXPECT_EQ(slurp(p), expectedFile(300));
  w.write(sampleAt(300));
  w.close();
  EXPECT_EQ(slurp(p), expectedFile(301));
}

TEST(CsvTimeseriesWriter, RowsAcrossManyChunkBoundariesReadBackExactly) {
  // one page per chunk: a row crosses a boundary every ~10 rows
  const fs::path dir = freshDir("chunks");
  const fs::path p = dir / "ts.csv";
  {
    CsvTimeseriesWriter w(p.string(), 1);
    for (std::uint64_t i = 0; i < 5000; ++i) w.write(sampleAt(i));
  }
  EXPECT_EQ(slurp(p), expectedFile(5000));
}

TEST(MappedAppendFile, ARecordLongerThanAChunkIsWrittenWhole) {
  const fs::path dir = freshDir("long_record");
  const fs::path p = dir / "f.txt";
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  std::string expected;
  {
    MappedAppendFile f(p.string(), page);
    const std::string first = "short\n";
    std::string longer;
    for (std::size_t i = 0; i < 3 * page + 17; ++i) longer += static_cast<char>('a' + i % 26);
    longer += '\n';
    std::string longest(10 * page, 'x');
    longest.back() = '\n';
    for (const std::string* r : std::initializer_list<const std::string*>{&first, &longer, &first, &longest, &first}) {
      f.append(*r);
      expected += *r;
      EXPECT_EQ(f.size(), expected.size());
    }
  }
  EXPECT_EQ(fs::file_size(p), expected.size());
  EXPECT_EQ(slurp(p), expected);
}

TEST(MappedAppendFile, ACreateThatFailsNamesThePath) {
  const fs::path p = freshDir("no_dir") / "missing" / "ts.csv";
  try {
    CsvTimeseriesWriter w(p.string());
    FAIL() << "created a file in a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

// a file that cannot grow (here: the file size limit, as a full disk would) is
// an exception naming the path, not a SIGBUS; what was written stays whole
TEST(MappedAppendFile, AFileThatCannotGrowThrowsNamingThePathAndKeepsItsRows) {
  const fs::path dir = freshDir("full");
  const fs::path p = dir / "ts.csv";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    std::uint64_t rows = 0;
    int code = 3;  // no error: wrong
    try {
      CsvTimeseriesWriter w(p.string(), 16 * 1024);
      for (; rows < 100000; ++rows) w.write(sampleAt(rows));
    } catch (const std::runtime_error& e) {
      code = std::string(e.what()).find(p.string()) != std::string::npos ? 0 : 4;
    }
    // the writer is gone (closed by its destructor): the rows it took are there, exactly
    if (code == 0 && slurp(p) != expectedFile(rows)) code = 5;
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: no error, 4: the message does not name the path, 5: the rows differ";
  EXPECT_GT(fs::file_size(p), header().size());
}

// a child writes rows as fast as it can and counts in shared memory each row
// write() returned from; SIGKILL at a random moment: every row counted is in
// the file, whole and exact, and the repair keeps exactly the complete ones
TEST(CsvTimeseriesWriter, SigkillMidRunLosesNoCompleteRow) {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> delay_us(0, 40000);
  for (const std::size_t chunk : {std::size_t{4096}, std::size_t{64 * 1024}, MappedAppendFile::kDefaultChunkBytes}) {
    for (int iteration = 0; iteration < 4; ++iteration) {
      const fs::path dir = freshDir("kill_" + std::to_string(chunk) + "_" + std::to_string(iteration));
      const fs::path p = dir / "ts.csv";
      auto* done = static_cast<std::atomic<std::uint64_t>*>(
          ::mmap(nullptr, sizeof(std::atomic<std::uint64_t>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0));
      ASSERT_NE(done, MAP_FAILED);
      new (done) std::atomic<std::uint64_t>(0);
      const pid_t pid = ::fork();
      ASSERT_GE(pid, 0);
      if (pid == 0) {
        CsvTimeseriesWriter w(p.string(), chunk);
        for (std::uint64_t i = 0;; ++i) {
          w.write(sampleAt(i));
          done->store(i + 1, std::memory_order_release);
        }
      }
      // some rows first, then a random moment
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
      while (done->load(std::memory_order_acquire) < 50 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
      ASSERT_EQ(::kill(pid, SIGKILL), 0);
      int status = 0;
      ::waitpid(pid, &status, 0);
      ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
      const std::uint64_t counted = done->load(std::memory_order_acquire);
      ::munmap(done, sizeof(std::atomic<std::uint64_t>));

      const std::string raw = slurp(p);
      const std::string kept(asvsim::completeLines(raw));
      // every row write() returned from, and perhaps the one after it (copied, not yet counted)
      const std::string at_least = expectedFile(counted);
      ASSERT_GE(kept.size(), at_least.size()) << "chunk " << chunk << ", " << counted << " rows counted";
      EXPECT_EQ(kept.substr(0, at_least.size()), at_least);
      const std::string extra = kept.substr(at_least.size());
      EXPECT_TRUE(extra.empty() || extra == rowAt(counted)) << extra;
      // past the complete rows: pieces of the next row at their places (memcpy may
      // store a row's end before its start), zero bytes everywhere else
      const std::string tail = raw.substr(kept.size());
      const std::string next_row = rowAt(counted + (extra.empty() ? 0 : 1));
      for (std::size_t k = 0; k < tail.size(); ++k) {
        if (tail[k] == '\0') continue;
        ASSERT_LT(k, next_row.size()) << "a byte past the next row's text";
        ASSERT_EQ(tail[k], next_row[k]) << "byte " << k << " of the next row";
      }
      // the repair cuts the file to the complete rows
      EXPECT_EQ(asvsim::repairLinesFile(p.string()), kept.size());
      EXPECT_EQ(slurp(p), kept);
      EXPECT_EQ(asvsim::repairLinesFile(p.string()), kept.size());
    }
  }
}

}  // namespace
