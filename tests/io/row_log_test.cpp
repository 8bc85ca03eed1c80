#include "io/row_log.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "test_dir.hpp"

class RowLogTest : public ScratchDir {};

std::vector<double> read_all(const std::string& path, std::size_t cols) {
  std::vector<double> all;
  gs::io::RowLog::read(path, cols, 7, [&](const double* rows, std::size_t n) { all.insert(all.end(), rows, rows + n * cols); });
  return all;
}

TEST_F(RowLogTest, ResumeAfterACutShortWriteKeepsExactlyTheCheckpointedRows) {
  const std::string p = path("s.rows");
  std::vector<double> expected;
  {
    auto log = gs::io::RowLog::create(p, 3);
    for (int i = 0; i < 2500; ++i) {  // more than one internal buffer
      const double row[3] = {i * 0.5, -i * 1.0, 1.0 / (i + 1)};
      log.append(row);
      expected.insert(expected.end(), row, row + 3);
    }
    log.flush();
    EXPECT_EQ(log.rows(), 2500u);
  }
  // A kill in the middle of a later write: rows past the checkpoint and half a row.
  {
    std::FILE* f = std::fopen(p.c_str(), "ab");
    const double junk[4] = {9, 9, 9, 9};
    std::fwrite(junk, 1, sizeof junk, f);
    std::fwrite(junk, 1, 12, f);
    std::fclose(f);
  }
  EXPECT_EQ(gs::io::RowLog::count_rows(p, 3), 2501u);  // the cut-short row is not counted
  {
    auto log = gs::io::RowLog::resume(p, 3, 2000);
    expected.resize(2000 * 3);
    const double row[3] = {1, 2, 3};
    log.append(row);
    expected.insert(expected.end(), row, row + 3);
    log.flush();
  }
  EXPECT_EQ(read_all(p, 3), expected);
}

TEST_F(RowLogTest, RefusesAForeignFileOrAWrongWidth) {
  { auto log = gs::io::RowLog::create(path("a.rows"), 4); }
  EXPECT_THROW(gs::io::RowLog::resume(path("a.rows"), 3, 0), gs::InputError);
  EXPECT_THROW(gs::io::RowLog::resume(path("a.rows"), 4, 1), gs::InputError);  // has 0 rows
  std::FILE* f = std::fopen(path("b.rows").c_str(), "wb");
  std::fputs("not a row log, not at all, but long enough to hold a header of 64 bytes......", f);
  std::fclose(f);
  EXPECT_THROW(gs::io::RowLog::count_rows(path("b.rows"), 4), gs::InputError);
}
