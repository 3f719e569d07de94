// `mien dataset` as a user runs it: shards whose union is the unsharded dataset byte for byte,
// a pre-empted run resumed, the merge's completeness checks, --shard auto from the job-array
// engines' variables, and the errors.

#include "support/RunCommand.h"
#include "support/TemporaryFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/wait.h>

namespace mien
{
namespace
{

namespace fs = std::filesystem;

using testing::RunResult;

std::string contents(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Every file under `folder` but the shard manifests, by relative path: what the dataset is.
std::map<std::string, std::string> datasetFiles(const fs::path& folder)
{
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
  {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.rfind("manifest-shard-", 0) != 0)
    {
      files[fs::relative(entry.path(), folder).string()] = contents(entry.path());
    }
  }
  return files;
}

class DatasetCli : public ::testing::Test
{
protected:
  // A small dataset of the default face: 7 items, two views, three lights.
  RunResult make(const fs::path& out, const std::string& more = "", const std::string& environment = "")
  {
    return testing::runMien(
      "dataset --count 7 --seed 11 --views front,three-quarter --lights studio,left,soft --size 64x64 "
      "--progress none -o " +
        out.string() + " " + more,
      environment);
  }

  testing::TemporaryFolder folder_{"mien-dataset"};
  const fs::path dir_ = folder_.path();
};

TEST_F(DatasetCli, ShardsTogetherAreTheUnshardedDatasetByteForByte)
{
  ASSERT_EQ(make(dir_ / "whole").exitCode, 0);
  for (int i = 0; i < 3; ++i)
  {
    const RunResult r = make(dir_ / "sharded", "--shard " + std::to_string(i) + "/3");
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  EXPECT_TRUE(fs::exists(dir_ / "sharded" / "manifest-shard-2-of-3.jsonl"));
  for (const char* folder : {"whole", "sharded"})
  {
    const RunResult r = testing::runMien(std::string("dataset merge ") + (dir_ / folder).string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(": 7 items from"), std::string::npos) << r.output;
  }
  const auto whole = datasetFiles(dir_ / "whole");
  EXPECT_EQ(whole.size(), 7u * 2 + 2); // 14 images, manifest.jsonl, manifest.csv
  EXPECT_TRUE(whole == datasetFiles(dir_ / "sharded"));
  // The record of an item: every primitive, its light, each view's image with its CRC.
  const std::string manifest = whole.at("manifest.jsonl");
  EXPECT_EQ(manifest.rfind("{\"mien_dataset\":1,\"seed\":11,\"count\":7,\"sampler\":\"library-mix\",\"size\":[64,64],"
                           "\"views\":[\"front\",\"three-quarter\"],\"lights\":[\"studio\",\"left\",\"soft\"],"
                           "\"source\":\"default face\",\"mien\":\"",
                           0),
            0u)
    << manifest.substr(0, 300);
  EXPECT_NE(manifest.find("{\"item\":6,\"light\":\""), std::string::npos);
  EXPECT_NE(manifest.find("\"jaw\":"), std::string::npos);
  EXPECT_NE(manifest.find("{\"view\":\"three-quarter\",\"file\":\"images/0000/00000006-three-quarter.png\",\"bytes\":"),
            std::string::npos);
  // Different views are different images.
  EXPECT_NE(whole.at("images/0000/00000003-front.png"), whole.at("images/0000/00000003-three-quarter.png"));
  // The CSV: a header, then one row per item.
  const std::string csv = whole.at("manifest.csv");
  EXPECT_EQ(csv.rfind("item,light,image_front,image_three-quarter,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 8);
}

TEST_F(DatasetCli, ARerunKeepsTheWholeItemsAndMakesTheRest)
{
  const fs::path out = dir_ / "resumed";
  ASSERT_EQ(make(out).exitCode, 0);
  // As if pre-empted: one image gone, another cut short, and the manifest's last line cut.
  fs::remove(out / "images/0000/00000002-front.png");
  fs::resize_file(out / "images/0000/00000005-three-quarter.png", 100);
  const fs::path manifest = out / "manifest-shard-0-of-1.jsonl";
  const std::string text = contents(manifest);
  std::ofstream(manifest, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() - 40);
  const RunResult r = make(out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("7 items in " + out.string() + " (4 kept from an earlier run)"), std::string::npos)
    << r.output;
  ASSERT_EQ(testing::runMien("dataset merge " + out.string()).exitCode, 0);
  ASSERT_EQ(testing::runMien("dataset merge " + (dir_ / "fresh").string()).exitCode, 1); // nothing there
  ASSERT_EQ(make(dir_ / "fresh").exitCode, 0);
  ASSERT_EQ(testing::runMien("dataset merge " + (dir_ / "fresh").string()).exitCode, 0);
  EXPECT_TRUE(datasetFiles(out) == datasetFiles(dir_ / "fresh"));
  // A finished shard run again makes nothing.
  EXPECT_NE(make(out).output.find("(7 kept from an earlier run)"), std::string::npos);
}

TEST_F(DatasetCli, TheMergeNamesWhatIsMissingOrTwice)
{
  const fs::path out = dir_ / "partial";
  ASSERT_EQ(make(out, "--shard 0/2").exitCode, 0);
  RunResult r = testing::runMien("dataset merge " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find(": the dataset is not complete:\n  3 items missing: 1, 3, 5"), std::string::npos) << r.output;
  // The same items made again as another shard count's shard.
  ASSERT_EQ(make(out, "--shard 1/2").exitCode, 0);
  ASSERT_EQ(make(out, "--shard 0/7").exitCode, 0);
  r = testing::runMien("dataset merge " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("item 0 is in both manifest-shard-0-of-2.jsonl and manifest-shard-0-of-7.jsonl"),
            std::string::npos)
    << r.output;
  // Another dataset's shard in the same folder.
  fs::remove(out / "manifest-shard-0-of-7.jsonl");
  const RunResult other =
    testing::runMien("dataset --count 7 --seed 12 --views front,three-quarter --lights studio,left,soft --size 64x64 "
                     "--progress none --shard 0/2 -o " +
                     out.string());
  EXPECT_EQ(other.exitCode, 1);
  EXPECT_NE(other.output.find("manifest-shard-0-of-2.jsonl: holds another dataset"), std::string::npos) << other.output;
  EXPECT_EQ(testing::runMien("dataset merge " + out.string()).exitCode, 0);
}

TEST_F(DatasetCli, TheShardComesFromTheJobArrayEnginesVariables)
{
  // Slurm: an array --array=1-3 (indices from 1), task 2 is the second shard of three.
  RunResult r =
    make(dir_ / "slurm", "--shard auto", "SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=3");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "slurm" / "manifest-shard-1-of-3.jsonl"));
  // Kubernetes Indexed Job: JOB_COMPLETION_INDEX with the count given.
  r = make(dir_ / "k8s", "--shard auto --shard-count 4", "JOB_COMPLETION_INDEX=3");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "k8s" / "manifest-shard-3-of-4.jsonl"));
  // GNU parallel: PARALLEL_SEQ counts from 1.
  r = make(dir_ / "parallel", "--shard auto", "PARALLEL_SEQ=1 MIEN_SHARD_COUNT=2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "parallel" / "manifest-shard-0-of-2.jsonl"));
  r = make(dir_ / "none", "--shard auto", "env -u SLURM_ARRAY_TASK_ID -u JOB_COMPLETION_INDEX -u PARALLEL_SEQ");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("--shard auto: none of SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX or PARALLEL_SEQ is set"),
            std::string::npos)
    << r.output;
  r = make(dir_ / "k8s-no-count", "--shard auto", "env -u MIEN_SHARD_COUNT JOB_COMPLETION_INDEX=0");
  EXPECT_NE(r.output.find("needs the number of shards: --shard-count K or MIEN_SHARD_COUNT"), std::string::npos)
    << r.output;
}

TEST_F(DatasetCli, ProgressAsJsonLinesAndBadOptionsNamed)
{
  RunResult r = testing::runMien("dataset --count 2 --size 32x32 --progress json -o " + (dir_ / "json").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("{\"shard\":[0,1],\"done\":2,\"total\":2,\"kept\":0,\"items_per_second\":"),
            std::string::npos)
    << r.output;
  const std::string out = " -o " + (dir_ / "bad").string();
  EXPECT_NE(testing::runMien("dataset --count 2 --views front,side" + out)
              .output.find("mien: dataset: unknown view \"side\" (known: "
                           "front, left, right, three-quarter, top)"),
            std::string::npos);
  EXPECT_NE(testing::runMien("dataset --count 2 --lights moon" + out)
              .output.find("unknown light \"moon\" (known: studio, left, "
                           "right, top, soft)"),
            std::string::npos);
  EXPECT_NE(testing::runMien("dataset --count 2 --sampler au" + out).output.find("unknown sampler \"au\""),
            std::string::npos);
  EXPECT_NE(testing::runMien("dataset --count 2 --shard 3/3" + out).output.find("--shard: expected 0 <= I < K"),
            std::string::npos);
  EXPECT_NE(testing::runMien("dataset" + out).output.find("--count N is required"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

} // namespace
} // namespace mien
