// A dataset folder never mixes runs (issue 12), from the CLI: generate refuses a folder holding
// another dataset unless --force, --resume checks it is the same dataset, a lock stops a second
// run, user files are never removed, verify reports what the manifest does not list and what it
// misses, merge refuses incomplete or hostile shards, segment and evaluate read the manifest's
// clouds, bad flags fail in one line, late failures leave nothing, and a full disk is survived.
#include <algorithm>
#include <csignal>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "CliRunner.hpp"

using namespace trellis::test;

namespace {

const std::string kScene = "--scene scenes/eval_reticular_bare.yaml ";

std::string generate(const std::string& options, const fs::path& out) {
  return "generate " + kScene + options + " --out " + out.string();
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

void expectOneLineFailure(const CliRun& run, const std::string& mention) {
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find(mention), std::string::npos) << run.err;
  EXPECT_EQ(lines(run.err), 1u) << run.err;
}

TEST(DatasetFolderCli, AnotherDatasetIsRefusedUnlessForced) {
  const fs::path dir = scratch("another");
  const fs::path out = dir / "out";
  ASSERT_EQ(runTrellis(generate("--count 2 --seed 3 --kitti", out), dir).exitCode, 0);
  const std::string before = treeDigest(out);
  const CliRun again = runTrellis(generate("--count 2 --seed 4", out), dir);
  expectOneLineFailure(again, "seed 3 here, 4 asked");
  EXPECT_NE(again.err.find("kitti true here, false asked"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(treeDigest(out), before) << "a refused run changes nothing";
  expectOneLineFailure(runTrellis(generate("--count 5 --seed 3 --kitti", out), dir), "count 2 here, 5 asked");

  const CliRun forced = runTrellis(generate("--count 2 --seed 4 --force", out), dir);
  ASSERT_EQ(forced.exitCode, 0) << forced.err;
  EXPECT_FALSE(fs::exists(out / "velodyne")) << "--force empties the folder first";
  const CliRun verify = runTrellis("dataset verify " + out.string(), dir);
  EXPECT_EQ(verify.exitCode, 0) << verify.out;
  // The same dataset again is no conflict: it makes the same bytes.
  const std::string made = treeDigest(out);
  ASSERT_EQ(runTrellis(generate("--count 2 --seed 4", out), dir).exitCode, 0);
  EXPECT_EQ(treeDigest(out), made);
}

TEST(DatasetFolderCli, ResumeChecksItIsTheSameDataset) {
  const fs::path dir = scratch("resume-same");
  const fs::path out = dir / "out";
  ASSERT_EQ(runTrellis(generate("--count 2 --seed 3", out), dir).exitCode, 0);
  const std::string yaml = slurp(out / "dataset.yaml");
  const CliRun seed = runTrellis(generate("--count 2 --seed 4 --resume", out), dir);
  expectOneLineFailure(seed, "seed 3 here, 4 asked");
  EXPECT_NE(seed.err.find("resume it with the options it was made with"), std::string::npos) << seed.err;
  expectOneLineFailure(runTrellis("generate --scene scenes/eval_reticular.yaml --count 2 --seed 3 --resume --out " +
                                      out.string(), dir),
                       "scene scenes/eval_reticular_bare.yaml here, scenes/eval_reticular.yaml asked");
  EXPECT_EQ(slurp(out / "dataset.yaml"), yaml) << "dataset.yaml is not rewritten by a refused run";
}

// A mesh the scene names draws the clouds as much as the scene's own text does: a changed mesh
// is another dataset, by its contents (a moved folder is the same one), and a folder made before
// the inputs were recorded still resumes.
TEST(DatasetFolderCli, ResumeChecksTheFilesTheSceneReads) {
  const fs::path dir = scratch("resume-inputs");
  const fs::path scenes = dir / "scenes";
  fs::create_directories(scenes);
  const std::string box = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                          "f 1 2 3\nf 1 3 4\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 3 4 8\nf 3 8 7\n";
  std::ofstream(dir / "crate.obj") << box;
  std::ofstream(scenes / "crate.yaml") << "ground: {z: 0}\nobjects:\n  - {type: mesh, file: ../crate.obj, count: 2, "
                                          "position: {uniform: [[-4, -4, 0], [4, 4, 0]]}}\n"
                                          "sensor: {region: {min: [0, 0, 1], max: [0, 0, 1]}}\n";
  const std::string args = "generate --scene " + (scenes / "crate.yaml").string() + " --count 1 --seed 3 --out ";
  const fs::path out = dir / "out";
  ASSERT_EQ(runTrellis(args + out.string(), dir).exitCode, 0);
  const std::string yaml = slurp(out / "dataset.yaml");
  EXPECT_NE(yaml.find("scene_inputs:\n  - path: ../crate.obj\n    sha256: "), std::string::npos) << yaml;
  ASSERT_EQ(runTrellis(args + out.string() + " --resume", dir).exitCode, 0) << "the same files resume";

  std::ofstream(dir / "crate.obj", std::ios::app) << "f 2 3 7\n";
  const CliRun changed = runTrellis(args + out.string() + " --resume", dir);
  expectOneLineFailure(changed, "the scene's input files (../crate.obj) have changed since this folder was made");
  EXPECT_EQ(slurp(out / "dataset.yaml"), yaml) << "a refused run changes nothing";

  // dataset.yaml of a folder made before scene_inputs existed: its inputs are not known, not "none".
  std::string old = yaml;
  const std::size_t from = old.find("# The files the scene reads");
  const std::size_t to = old.find("# The scene and sensor files");
  ASSERT_NE(from, std::string::npos);
  old.erase(from, to - from);
  std::ofstream(out / "dataset.yaml", std::ios::trunc) << old;
  EXPECT_EQ(runTrellis(args + out.string() + " --resume", dir).exitCode, 0) << slurp(dir / "stderr");
}

TEST(DatasetFolderCli, UserFilesAreNeverRemovedAndVerifyReportsThem) {
  const fs::path dir = scratch("user-files");
  const fs::path plain = dir / "plain";
  fs::create_directories(plain);
  std::ofstream(plain / ".config.tmpl") << "mine";
  expectOneLineFailure(runTrellis(generate("--count 1", plain), dir), "not empty and not a Trellis dataset");
  expectOneLineFailure(runTrellis(generate("--count 1 --force", plain), dir), "--force does not empty it");
  EXPECT_EQ(slurp(plain / ".config.tmpl"), "mine");

  const fs::path out = dir / "out";
  ASSERT_EQ(runTrellis(generate("--count 2", out), dir).exitCode, 0);
  std::ofstream(out / "clouds" / ".config.tmpl") << "mine";
  std::ofstream(out / "clouds" / ".000001.pcd.tmp4194999") << "a killed run's";
  const CliRun verify = runTrellis("dataset verify " + out.string(), dir);
  EXPECT_NE(verify.exitCode, 0);
  EXPECT_NE(verify.out.find(".config.tmpl: not listed in the manifest"), std::string::npos) << verify.out;
  EXPECT_NE(verify.out.find(".000001.pcd.tmp4194999: leftover temporary file"), std::string::npos) << verify.out;
  ASSERT_EQ(runTrellis(generate("--count 2 --resume", out), dir).exitCode, 0);
  EXPECT_EQ(slurp(out / "clouds" / ".config.tmpl"), "mine") << "a user's hidden file survives";
  EXPECT_FALSE(fs::exists(out / "clouds" / ".000001.pcd.tmp4194999")) << "a run's own temporary is removed";
}

TEST(DatasetFolderCli, ASecondRunIntoTheFolderStopsAtOnce) {
  const fs::path dir = scratch("lock");
  const fs::path out = dir / "out";
  const std::string first = "cd '" + kSource + "' && exec '" + kTrellis + "' " +
                            generate("--count 400 --seed 7 --threads 1", out) + " > /dev/null 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", first.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 2000 && !fs::exists(out / "dataset.yaml"); ++i) usleep(5000);
  const CliRun second = runTrellis(generate("--count 400 --seed 7 --threads 1 --resume", out), dir);
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  expectOneLineFailure(second, "another trellis run is writing this folder (pid " + std::to_string(pid) + " on host ");

  // The killed run's lock is taken over by the next run, which says so.
  const CliRun resumed = runTrellis(generate("--count 2 --seed 7 --force", out), dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("took over the lock of pid " + std::to_string(pid)), std::string::npos) << resumed.err;
  EXPECT_FALSE(fs::exists(out / ".trellis-lock")) << "a finished run removes its lock";
}

TEST(DatasetFolderCli, VerifyChecksCompletenessAgainstDatasetYaml) {
  const fs::path dir = scratch("complete");
  const fs::path out = dir / "out";
  ASSERT_EQ(runTrellis(generate("--count 3", out), dir).exitCode, 0);
  const std::string whole = treeDigest(out);
  // A record and its cloud removed: the manifest is consistent, but not the dataset.
  std::string manifest = slurp(out / "manifest.jsonl");
  const std::size_t second = manifest.find('\n') + 1;
  const std::size_t third = manifest.find('\n', second) + 1;
  std::ofstream(out / "manifest.jsonl", std::ios::binary) << manifest.substr(0, second) + manifest.substr(third);
  fs::remove(out / "clouds" / "000001.pcd");
  const CliRun verify = runTrellis("dataset verify " + out.string(), dir);
  EXPECT_NE(verify.exitCode, 0);
  EXPECT_NE(verify.out.find("lists 2 of the 3 clouds dataset.yaml counts (missing 1)"), std::string::npos) << verify.out;
  ASSERT_EQ(runTrellis(generate("--count 3 --resume", out), dir).exitCode, 0);
  EXPECT_EQ(treeDigest(out), whole);

  // A truncated manifest line: verify's advice (--resume) works, to the same bytes.
  std::ofstream(out / "manifest.jsonl", std::ios::binary) << manifest.substr(0, third + 40);
  const CliRun truncated = runTrellis("dataset verify " + out.string(), dir);
  EXPECT_NE(truncated.exitCode, 0);
  EXPECT_NE(truncated.out.find("manifest.jsonl:3: not a manifest record"), std::string::npos) << truncated.out;
  EXPECT_NE(truncated.out.find("generate --resume"), std::string::npos) << truncated.out;
  const CliRun resumed = runTrellis(generate("--count 3 --resume", out), dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(treeDigest(out), whole);
}

TEST(DatasetFolderCli, ManifestPathsStayInsideTheDataset) {
  const fs::path dir = scratch("hostile");
  const fs::path data = dir / "data" / "shard";
  ASSERT_EQ(runTrellis(generate("--count 2", data), dir).exitCode, 0);
  std::ofstream(dir / "data" / "payload.txt") << "not the dataset's";
  std::string manifest = slurp(data / "manifest.jsonl");
  const std::size_t at = manifest.find("\"clouds/000000.pcd\"");
  ASSERT_NE(at, std::string::npos);
  manifest.replace(at, 19, "\"../payload.txt\"");
  std::ofstream(data / "manifest.jsonl", std::ios::binary) << manifest;
  const CliRun verify = runTrellis("dataset verify " + data.string(), dir);
  EXPECT_NE(verify.exitCode, 0);
  EXPECT_NE(verify.out.find("'../payload.txt' is outside the dataset folder"), std::string::npos) << verify.out;
  const CliRun merge = runTrellis("dataset merge --out " + (dir / "merged" / "inner").string() + " " + data.string(), dir);
  expectOneLineFailure(merge, "'../payload.txt' is outside the dataset folder");
  EXPECT_FALSE(fs::exists(dir / "merged")) << "merge wrote something";
  const CliRun segment = runTrellis("segment --config hybrid --in " + data.string() + " --out " + (dir / "pred").string(), dir);
  expectOneLineFailure(segment, "is outside the dataset folder");
}

TEST(DatasetFolderCli, MergeRefusesAnIncompleteShardSet) {
  const fs::path dir = scratch("merge");
  const std::string run = "--count 4 --seed 2 --shard ";
  ASSERT_EQ(runTrellis(generate(run + "0/2", dir / "s0"), dir).exitCode, 0);
  ASSERT_EQ(runTrellis(generate(run + "1/2", dir / "s1"), dir).exitCode, 0);
  EXPECT_EQ(runTrellis("dataset verify " + (dir / "s0").string(), dir).exitCode, 0) << "a shard is complete as a shard";
  const CliRun alone = runTrellis("dataset merge --out " + (dir / "m").string() + " " + (dir / "s0").string(), dir);
  expectOneLineFailure(alone, "the shards hold 2 of the 4 clouds");
  EXPECT_FALSE(fs::exists(dir / "m"));
  // A shard folder resumed as another shard is another dataset.
  expectOneLineFailure(runTrellis(generate(run + "1/2 --resume", dir / "s0"), dir), "shard 0/2 here, 1/2 asked");
  const CliRun both = runTrellis("dataset merge --out " + (dir / "m").string() + " " + (dir / "s0").string() + " " +
                                     (dir / "s1").string(), dir);
  ASSERT_EQ(both.exitCode, 0) << both.err;
  EXPECT_EQ(runTrellis("dataset verify " + (dir / "m").string(), dir).exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / "m" / "shard.yaml"));
  expectOneLineFailure(runTrellis("dataset merge --out " + (dir / "m").string() + " " + (dir / "s0").string() + " " +
                                      (dir / "s1").string(), dir),
                       "not empty");
}

TEST(DatasetFolderCli, SegmentAndEvaluateReadTheManifestsClouds) {
  const fs::path dir = scratch("listing");
  const fs::path out = dir / "out";
  ASSERT_EQ(runTrellis(generate("--count 2 --seed 5", out), dir).exitCode, 0);
  fs::copy_file(out / "clouds" / "000001.pcd", out / "clouds" / "000004.pcd");  // a stale extra cloud
  const fs::path pred = dir / "pred";
  const CliRun segment = runTrellis("segment --config hybrid --threads 1 --in " + out.string() + " --out " + pred.string(), dir);
  ASSERT_EQ(segment.exitCode, 0) << segment.err;
  EXPECT_NE(segment.out.find("segmented 2 clouds (those " + (out / "manifest.jsonl").string() + " lists)"),
            std::string::npos) << segment.out;
  EXPECT_FALSE(fs::exists(pred / "clouds" / "000004.pcd"));
  const CliRun evaluate = runTrellis("evaluate --truth " + out.string() + " --pred " + pred.string() + " --out " +
                                         (dir / "report").string(), dir);
  ASSERT_EQ(evaluate.exitCode, 0) << evaluate.err;
  EXPECT_NE(evaluate.out.find("2 clouds (those " + (out / "manifest.jsonl").string() + " lists)"), std::string::npos)
      << evaluate.out;
  fs::remove(out / "clouds" / "000001.pcd");
  const fs::path pred2 = dir / "pred2";
  const CliRun missing = runTrellis("segment --config hybrid --in " + out.string() + " --out " + pred2.string(), dir);
  expectOneLineFailure(missing, (out / "clouds" / "000001.pcd").string() + ": listed in ");
  EXPECT_FALSE(fs::exists(pred2)) << "a rejected segment run leaves no folder";
}

TEST(DatasetFolderCli, AbsurdFlagsFailInOneLineBeforeWriting) {
  const fs::path dir = scratch("flags");
  const fs::path out = dir / "out";
  expectOneLineFailure(runTrellis(generate("--count 1000000000000", out), dir), "--count 1000000000000 is more than");
  expectOneLineFailure(runTrellis(generate("--count 4 --shard 1/-3", out), dir), "--shard '1/-3' must be K/N");
  expectOneLineFailure(runTrellis(generate("--count 4 --shard 3/2", out), dir), "needs 0 <= K < N");
  EXPECT_FALSE(fs::exists(out));
  const CliRun threads = runTrellis(generate("--count 1 --threads 100000", out), dir);
  ASSERT_EQ(threads.exitCode, 0) << threads.err;
  EXPECT_NE(threads.err.find("note: --threads 100000 is more than the"), std::string::npos) << threads.err;
}

TEST(DatasetFolderCli, LateFailuresOfSegmentAndEvaluateLeaveNoPartialOutputs) {
  const fs::path dir = scratch("late");
  const fs::path data = dir / "data";
  ASSERT_EQ(runTrellis(generate("--count 2", data), dir).exitCode, 0);
  const fs::path pred = dir / "pred";
  fs::create_directories(pred / "timings.csv");  // the last file cannot be written
  const CliRun segment = runTrellis("segment --config hybrid --in " + data.string() + " --out " + pred.string(), dir);
  expectOneLineFailure(segment, (pred / "timings.csv").string());
  EXPECT_EQ(segment.err.find("Success"), std::string::npos) << segment.err;
  EXPECT_FALSE(fs::exists(pred / "clouds")) << "no clouds without their timings";
  fs::remove(pred / "timings.csv");
  ASSERT_EQ(runTrellis("segment --config hybrid --in " + data.string() + " --out " + pred.string(), dir).exitCode, 0);

  const fs::path report = dir / "report";
  fs::create_directories(report / "report.html");
  const CliRun evaluate = runTrellis("evaluate --truth " + data.string() + " --pred " + pred.string() + " --out " +
                                         report.string(), dir);
  expectOneLineFailure(evaluate, (report / "report.html").string() + ": is a folder");
  EXPECT_FALSE(fs::exists(report / "per_cloud.csv"));
  EXPECT_FALSE(fs::exists(report / "summary.json"));
  EXPECT_FALSE(fs::exists(report / "pictures"));
}

// `trellis ARGS` in a child process whose files may not grow past `limit` bytes (RLIMIT_FSIZE):
// every write beyond it fails with EFBIG, exactly as a disk that fills up mid-file.
CliRun runTrellisWithFileLimit(const std::string& args, const fs::path& dir, rlim_t limit) {
  const pid_t pid = fork();
  if (pid == 0) {
    const rlimit cap{limit, limit};
    signal(SIGXFSZ, SIG_IGN);  // the default action would kill the process instead of failing the write
    setrlimit(RLIMIT_FSIZE, &cap);
    const std::string command = "cd '" + kSource + "' && exec '" + kTrellis + "' " + args + " > '" +
                                (dir / "stdout").string() + "' 2> '" + (dir / "stderr").string() + "'";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), slurp(dir / "stdout"), slurp(dir / "stderr")};
}

TEST(DatasetFolderCli, AFullDiskStopsTheRunAndResumeCompletesIt) {
  const fs::path dir = scratch("full");
  const fs::path whole = dir / "whole", out = dir / "out";
  for (const char* encoding : {"binary", "ascii"}) {
    SCOPED_TRACE(encoding);
    fs::remove_all(whole);
    fs::remove_all(out);
    const std::string options = std::string("--count 3 --seed 9 --kitti --encoding ") + encoding;
    ASSERT_EQ(runTrellis(generate(options, whole), dir).exitCode, 0);
    // Room for dataset.yaml and the KITTI files, not for a cloud.
    const CliRun full = runTrellisWithFileLimit(generate(options, out), dir, 400000);
    expectOneLineFailure(full, (out / "clouds").string());
    EXPECT_NE(full.err.find("File too large (the file needs about "), std::string::npos) << full.err;
    EXPECT_NE(full.err.find(" free on its disk"), std::string::npos) << full.err;
    for (const auto& entry : fs::recursive_directory_iterator(out)) {
      const std::string name = entry.path().filename().string();
      EXPECT_FALSE(entry.path().extension() == ".pcd") << "partial cloud " << entry.path();
      EXPECT_NE(name[0], '.') << "temporary left behind: " << entry.path();
    }
    EXPECT_FALSE(fs::exists(out / "manifest.jsonl"));
    const CliRun resumed = runTrellis(generate(options + " --resume", out), dir);
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
    EXPECT_EQ(treeDigest(out), treeDigest(whole));
  }
}

// The same on a real full disk: a 4 MB tmpfs holds one cloud and its KITTI files, not two. Needs
// root (CI runs as root) and a kernel that lets it mount.
TEST(DatasetFolderCli, ARealFullDiskStopsTheRunAndResumeAfterFreeingSpaceCompletesIt) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
  const fs::path dir = scratch("tmpfs");
  const fs::path disk = dir / "disk";
  fs::create_directories(disk);
  if (std::system(("mount -t tmpfs -o size=4m tmpfs '" + disk.string() + "' 2> /dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (no CAP_SYS_ADMIN?)";
  struct Unmount {
    fs::path disk;
    ~Unmount() { std::system(("umount '" + disk.string() + "'").c_str()); }
  } unmount{disk};
  const std::string options = "--count 4 --seed 9 --kitti --threads 1";
  ASSERT_EQ(runTrellis(generate(options, dir / "whole"), dir).exitCode, 0);
  const fs::path out = disk / "out";
  const CliRun full = runTrellis(generate(options, out), dir);
  EXPECT_NE(full.exitCode, 0);
  EXPECT_NE(full.err.find("cannot write: No space left on device (the file needs about "), std::string::npos) << full.err;
  EXPECT_NE(full.err.find(" free on its disk; free some space, then run again: generate with --resume keeps what is done)"), std::string::npos) << full.err;
  EXPECT_EQ(lines(full.err), 1u) << full.err;
  EXPECT_FALSE(fs::exists(out / "manifest.jsonl"));
  for (const auto& entry : fs::recursive_directory_iterator(out))
    EXPECT_NE(entry.path().filename().string()[0], '.') << "temporary left behind: " << entry.path();
  ASSERT_EQ(std::system(("mount -o remount,size=64m '" + disk.string() + "'").c_str()), 0);
  const CliRun resumed = runTrellis(generate(options + " --resume", out), dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("already complete"), std::string::npos) << resumed.out;
  EXPECT_EQ(treeDigest(out), treeDigest(dir / "whole"));
}

// `dataset cut` writes only a folder of its own: never the input, never a generated dataset; an
// earlier cut's clouds are replaced as a whole, and a failed cut leaves the folder as it was.
TEST(DatasetFolderCli, CutWritesOnlyItsOwnFolder) {
  const fs::path dir = scratch("cut_owner");
  const fs::path data = dir / "data", other = dir / "other", cut = dir / "cut";
  ASSERT_EQ(runTrellis(generate("--count 3 --seed 3", data), dir).exitCode, 0);
  ASSERT_EQ(runTrellis(generate("--count 2 --seed 4", other), dir).exitCode, 0);
  const std::string before = treeDigest(other);
  expectOneLineFailure(runTrellis("dataset cut --in " + data.string() + " --out " + data.string(), dir),
                       "is the input folder");
  expectOneLineFailure(runTrellis("dataset cut --in " + data.string() + " --out " + other.string(), dir),
                       "not made by `dataset cut`");
  EXPECT_EQ(treeDigest(other), before);

  ASSERT_EQ(runTrellis("dataset cut --in " + data.string() + " --out " + cut.string() + " --points 5000", dir).exitCode, 0);
  EXPECT_TRUE(fs::is_regular_file(cut / "cut.yaml"));
  EXPECT_TRUE(fs::is_regular_file(cut / "clouds/000002.pcd"));
  // A second cut of fewer clouds replaces the first cut's clouds, leaving none of them behind.
  ASSERT_EQ(runTrellis("dataset cut --in " + other.string() + " --out " + cut.string() + " --points 5000", dir).exitCode, 0);
  EXPECT_FALSE(fs::exists(cut / "clouds/000002.pcd"));
  EXPECT_TRUE(fs::is_regular_file(cut / "clouds/000001.pcd"));
  const std::string cutDigest = treeDigest(cut);
  // A bad input cloud: nothing changes in the cut folder, and a new folder is not left behind.
  std::ofstream(data / "clouds/000001.pcd", std::ios::trunc) << "VERSION 0.7\nFIELDS x\n";
  expectOneLineFailure(runTrellis("dataset cut --in " + data.string() + " --out " + cut.string(), dir), "000001.pcd");
  EXPECT_EQ(treeDigest(cut), cutDigest);
  expectOneLineFailure(runTrellis("dataset cut --in " + data.string() + " --out " + (dir / "new").string(), dir),
                       "000001.pcd");
  EXPECT_FALSE(fs::exists(dir / "new"));
}

}  // namespace
