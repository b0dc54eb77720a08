// The one CSV tokenizer, and the first data row of a CSV recording read by the recording
// reader itself (the find pipeline's shared reference angle and time origin).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/csv_fields.h"
#include "core/recording/csv_recording.h"

namespace nf {
namespace {

namespace fs = std::filesystem;

using Fields = std::vector<std::string_view>;

TEST(CsvFields, SplitsAtEveryCommaAndKeepsEmptyFields) {
    EXPECT_EQ(splitCsvFields("1.5,2.5,3"), (Fields{"1.5", "2.5", "3"}));
    EXPECT_EQ(splitCsvFields(" a , b"), (Fields{" a ", " b"}));
    EXPECT_EQ(splitCsvFields("a,,b"), (Fields{"a", "", "b"}));
    EXPECT_EQ(splitCsvFields(",x,"), (Fields{"", "x", ""}));
    EXPECT_EQ(splitCsvFields(""), (Fields{""}));
    EXPECT_EQ(splitCsvFields("no comma"), (Fields{"no comma"}));
}

class CsvFirstRow : public ::testing::Test {
protected:
    std::string write(const std::string& text) {
        const fs::path p = fs::temp_directory_path() /
                           ("nf_first_row_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++) + ".csv");
        std::ofstream(p, std::ios::binary) << text;
        paths_.push_back(p);
        return p.string();
    }
    void TearDown() override {
        for (const fs::path& p : paths_) fs::remove(p);
    }

private:
    std::vector<fs::path> paths_;
    int counter_ = 0;
};

TEST_F(CsvFirstRow, IsTheRowAfterCommentsAndHeader) {
    const auto first = readCsvFirstRow(write("# comment\n#another\ntime_s,angle_deg,pulses\n12.5,90,0\n12.6,91,5\n"));
    ASSERT_TRUE(first);
    EXPECT_EQ(first->time_s, 12.5);
    EXPECT_NEAR(first->angle_rad, std::acos(0.0), 1e-15);  // 90 degrees
}

TEST_F(CsvFirstRow, ReadsAsTheRecordingReaderDoes) {
    // A spreadsheet's BOM before a comment line, and CRLF line ends: the reader accepts both,
    // so the first row must be found the same way (the old copy took the comment for the header).
    const auto first = readCsvFirstRow(write("\xEF\xBB\xBF# exported\r\ntime_s,angle_deg,pulses\r\n3.25,180,0\r\n"));
    ASSERT_TRUE(first);
    EXPECT_EQ(first->time_s, 3.25);
    EXPECT_NEAR(first->angle_rad, 2.0 * std::acos(0.0), 1e-15);
}

TEST_F(CsvFirstRow, NothingWhenThereIsNoValidFirstRow) {
    EXPECT_FALSE(readCsvFirstRow(write("time_s,angle_deg,pulses\n")));
    EXPECT_FALSE(readCsvFirstRow(write("time_s,angle_deg,pulses\n1.0,abc,0\n")));
    EXPECT_FALSE(readCsvFirstRow(write("wrong,header\n1.0,2.0,0\n")));
    EXPECT_FALSE(readCsvFirstRow(write("")));
    EXPECT_FALSE(readCsvFirstRow((fs::temp_directory_path() / "nf_no_such_first_row.csv").string()));
    EXPECT_FALSE(readCsvFirstRow(fs::temp_directory_path().string()));  // a directory
}

}  // namespace
}  // namespace nf
