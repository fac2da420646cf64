#include "dcisoAtomicOutput.h"
#include "dcisoConnectednessPair.h"
#include "dcisoIndexToPhysical.h"
#include "dcisoLargeArrayAllocator.h"
#include "dcisoResourceChecks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <new>
#include <numeric>
#include <stdexcept>

#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

TEST(ConnectednessPair, ParsesExactlyTheFourValidPairs)
{
  EXPECT_EQ(dciso::ParseConnectednessPair("6,18"), dciso::ConnectednessPair::Pair6_18);
  EXPECT_EQ(dciso::ParseConnectednessPair("6,26"), dciso::ConnectednessPair::Pair6_26);
  EXPECT_EQ(dciso::ParseConnectednessPair("18,6"), dciso::ConnectednessPair::Pair18_6);
  EXPECT_EQ(dciso::ParseConnectednessPair("26,6"), dciso::ConnectednessPair::Pair26_6);
  for (const char * bad : { "6,6", "18,18", "26,26", "6, 18", "6;18", "", "6", "18,26", "26,18" })
  {
    EXPECT_THROW(dciso::ParseConnectednessPair(bad), std::invalid_argument) << bad;
  }
  for (const auto pair : dciso::AllConnectednessPairs)
  {
    EXPECT_EQ(dciso::ParseConnectednessPair(dciso::ToString(pair)), pair);
    EXPECT_TRUE(dciso::InnerAdjacency(pair) == 6 || dciso::OuterAdjacency(pair) == 6);
    EXPECT_NE(dciso::InnerAdjacency(pair), dciso::OuterAdjacency(pair));
  }
}

TEST(AtomicOutput, CommitMovesAllFilesAndAbandonLeavesNothing)
{
  const fs::path folder = fs::temp_directory_path() / "dciso-atomic-test";
  fs::remove_all(folder);
  fs::create_directories(folder);
  {
    dciso::AtomicOutput output((folder / "a.mhd").string());
    std::ofstream((fs::path(output.TemporaryPath()).parent_path() / "a.raw").string()) << "data";
    std::ofstream(output.TemporaryPath()) << "header";
    EXPECT_FALSE(fs::exists(folder / "a.mhd"));
    output.Commit();
  }
  EXPECT_TRUE(fs::exists(folder / "a.mhd"));
  EXPECT_TRUE(fs::exists(folder / "a.raw"));
  {
    dciso::AtomicOutput output((folder / "b.vtp").string());
    std::ofstream(output.TemporaryPath()) << "half written";
    // no Commit: an error happened
  }
  EXPECT_FALSE(fs::exists(folder / "b.vtp"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto & e : fs::directory_iterator(folder))
  {
    ++entries;
  }
  EXPECT_EQ(entries, 2u) << "no temporary folder may remain";
  EXPECT_THROW(dciso::AtomicOutput((folder / "missing-dir" / "c.vtp").string()), std::runtime_error);
  fs::remove_all(folder);
}

namespace
{
std::size_t EntriesIn(const fs::path & folder)
{
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto & e : fs::directory_iterator(folder))
  {
    ++entries;
  }
  return entries;
}

/** Forks a writer that opens an output in `folder`, writes half a file and raises `signal`
 * (after installing dciso's handlers when `handlers`); returns its pid and wait status. */
std::pair<pid_t, int> HalfWriteThenRaise(const fs::path & folder, int signal, bool handlers)
{
  const pid_t child = fork();
  if (child == 0)
  {
    if (handlers)
    {
      dciso::RemovePartialOutputsOnSignals();
    }
    dciso::AtomicOutput output((folder / "s.vtp").string());
    std::ofstream(output.TemporaryPath()) << "half written";
    raise(signal);
    _exit(0); // not reached
  }
  int status = 0;
  return { child > 0 && waitpid(child, &status, 0) == child ? child : -1, status };
}
} // namespace

TEST(AtomicOutput, ATerminatedWriterLeavesNoTemporaryFolder)
{
  // A child process writes half a file, then gets SIGTERM: the handler removes its temporary
  // folder and ends it by that signal. Without RemovePartialOutputsOnSignals the folder stays.
  const fs::path folder = fs::temp_directory_path() / "dciso-atomic-signal-test";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const auto [child, status] = HalfWriteThenRaise(folder, SIGTERM, true);
  ASSERT_GT(child, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_EQ(EntriesIn(folder), 0u) << "the temporary folder of the terminated writer remains";
  fs::remove_all(folder);
}

TEST(AtomicOutput, RemovesTheTemporariesThatKilledRunsLeftForTheSameFile)
{
  // SIGKILL cannot be caught: the folder stays until the next output of the same name, which
  // removes it when its writer's pid is gone. Another file's folder, and a live writer's, stay.
  const fs::path folder = fs::temp_directory_path() / "dciso-atomic-stale-test";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const auto [child, status] = HalfWriteThenRaise(folder, SIGKILL, false);
  ASSERT_GT(child, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  ASSERT_EQ(EntriesIn(folder), 1u);
  const fs::path live = folder / (".dciso-partial-s.vtp-" + std::to_string(getpid()) + "-live00");
  const fs::path other = folder / (".dciso-partial-t.vtp-" + std::to_string(child) + "-other0");
  fs::create_directories(live);
  fs::create_directories(other);
  dciso::WriteTextFileAtomically((folder / "s.vtp").string(), "done");
  EXPECT_TRUE(fs::exists(folder / "s.vtp"));
  EXPECT_TRUE(fs::exists(live)) << "a live writer's folder was removed";
  EXPECT_TRUE(fs::exists(other)) << "another file's folder was removed";
  EXPECT_EQ(EntriesIn(folder), 3u) << "the killed run's folder remains";
  fs::remove_all(folder);
}

TEST(AtomicOutput, Extensions)
{
  EXPECT_EQ(dciso::LowerCaseExtension("/a/b/Head.NII.GZ"), ".nii.gz");
  EXPECT_EQ(dciso::LowerCaseExtension("e.nrrd"), ".nrrd");
  EXPECT_EQ(dciso::LowerCaseExtension("noext"), "");
  EXPECT_EQ(dciso::StripExtension("/x/e.nii.gz"), "/x/e");
}

TEST(ResourceChecks, MemoryAndOverflow)
{
  EXPECT_GT(dciso::AvailableMemoryBytes(), 0u);
  EXPECT_THROW(dciso::CheckedByteCount({ 1u << 30, 1u << 30, 1u << 30 }, 8, "image"), std::length_error);
  EXPECT_EQ(dciso::CheckedByteCount({ 2, 3, 4 }, 8, "image"), 192u);
  EXPECT_THROW(dciso::CheckAllocationFits(dciso::CheckedByteCount({ 100000, 100000, 100000 }, 1, "x"), "image"),
               std::length_error);
  EXPECT_NO_THROW(dciso::CheckAllocationFits(1024, "small"));
}

TEST(ResourceChecks, DirectionMustBeARotationPossiblyFlipped)
{
  const std::array<std::array<double, 3>, 3> identity{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
  const std::array<std::array<double, 3>, 3> flipped{ { { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 1 } } };
  const std::array<std::array<double, 3>, 3> sheared{ { { 1, 0.5, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
  EXPECT_NO_THROW(dciso::CheckDirectionIsOrthogonal(identity));
  EXPECT_NO_THROW(dciso::CheckDirectionIsOrthogonal(flipped));
  EXPECT_DOUBLE_EQ(dciso::Determinant(flipped), -1.0);
  EXPECT_THROW(dciso::CheckDirectionIsOrthogonal(sheared), std::invalid_argument);
}

TEST(LargeArrayAllocator, LargeArraysSitOnHugePageBoundariesAndKeepTheirValues)
{
  // 3 MiB of 8-byte values: a large array, 2 MiB-aligned; grown past a second huge page and
  // shrunk below the threshold, its values survive every reallocation.
  dciso::LargeArray<std::uint64_t> values(3 * dciso::LargeArrayBytes / 8 / 2);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(values.data()) % dciso::LargeArrayBytes, 0u);
  std::iota(values.begin(), values.end(), std::uint64_t(7));
  values.resize(5 * dciso::LargeArrayBytes / 8 / 2);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(values.data()) % dciso::LargeArrayBytes, 0u);
  for (std::size_t i = 0; i < 3 * dciso::LargeArrayBytes / 8 / 2; ++i)
  {
    ASSERT_EQ(values[i], 7 + i);
  }
  values.resize(1000);
  values.shrink_to_fit();
  EXPECT_EQ(values.capacity(), 1000u);
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    ASSERT_EQ(values[i], 7 + i);
  }
  // Values given on construction are written; only default-constructed ones are left as they are.
  const dciso::LargeArray<char> filled(dciso::LargeArrayBytes + 1, 3);
  EXPECT_EQ(std::count(filled.begin(), filled.end(), 3), std::ptrdiff_t(filled.size()));
  // Sizes that cannot be had fail cleanly instead of wrapping around to a small block.
  EXPECT_THROW(dciso::AllocateLargeArray(std::size_t(-1)), std::bad_alloc);
  dciso::LargeArrayAllocator<std::uint64_t> allocator;
  EXPECT_THROW(static_cast<void>(allocator.allocate(std::size_t(-1) / 4)), std::bad_array_new_length);
}

#if defined(__linux__)
namespace
{
/** The resident memory of this process, in bytes (/proc/self/statm). */
std::size_t ResidentBytes()
{
  std::ifstream statm("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}
} // namespace

TEST(LargeArrayAllocator, AFreedLargeArrayIsGivenBackToTheSystemAtOnce)
{
  // Below malloc's mmap threshold, which grows as mapped blocks are freed (here to 30 MiB), a
  // 24 MiB block comes from malloc's heap, and a freed one stays resident there. The pipeline's
  // stages each free their large arrays for the next stage: they must leave the process.
  constexpr std::size_t MiB = std::size_t(1) << 20;
  void * raiser = std::malloc(30 * MiB);
  ASSERT_NE(raiser, nullptr);
  static_cast<char * volatile>(raiser)[0] = 1;
  std::free(raiser);
  const std::size_t before = ResidentBytes();
  auto values = std::make_unique<dciso::LargeArray<char>>(24 * MiB, 1); // written: resident
  const std::size_t filled = ResidentBytes();
  EXPECT_GE(filled, before + 20 * MiB);
  values.reset();
  EXPECT_LE(ResidentBytes(), filled - 20 * MiB);
}
#endif

TEST(IndexToPhysical, IsOriginPlusDirectionTimesSpacingAndExactForTheIdentity)
{
  // The identity direction with a zero origin gives exactly index * spacing (the surfaces of
  // axis-aligned images do not change when the map became the full one).
  const auto scaled = dciso::IndexToPhysical::FromSpacing({ 0.7, 1.0, 1.6 });
  const std::array<double, 3> i{ 3.5, -0.5, 7.0009765625 };
  const auto p = scaled.Apply(i);
  EXPECT_EQ(p[0], 3.5 * 0.7);
  EXPECT_EQ(p[1], -0.5);
  EXPECT_EQ(p[2], 7.0009765625 * 1.6);
  EXPECT_FALSE(scaled.Flips());
  // A rotation about z by 90 degrees with a flip of z, spacing and a far origin.
  const dciso::IndexToPhysical m(
    { -118.7, -132.2, 22.8 }, { 0.5, 2.0, 3.0 }, { { { 0, -1, 0 }, { 1, 0, 0 }, { 0, 0, -1 } } });
  EXPECT_TRUE(m.Flips());
  const auto q = m.Apply({ 1, 2, 3 });
  EXPECT_DOUBLE_EQ(q[0], -118.7 - 4.0);
  EXPECT_DOUBLE_EQ(q[1], -132.2 + 0.5);
  EXPECT_DOUBLE_EQ(q[2], 22.8 - 9.0);
  const auto back = m.Inverse(q);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(back[k], double(k + 1), 1e-12);
  }
  // The bounding box of one voxel cube, along each physical axis.
  const auto extent = m.CubeExtent();
  EXPECT_DOUBLE_EQ(extent[0], 2.0);
  EXPECT_DOUBLE_EQ(extent[1], 0.5);
  EXPECT_DOUBLE_EQ(extent[2], 3.0);
  // The pointer form and the array form are the same function.
  double out[3];
  const double in[3] = { 1, 2, 3 };
  m.Apply(in, out);
  EXPECT_EQ(out[0], q[0]);
  EXPECT_EQ(out[1], q[1]);
  EXPECT_EQ(out[2], q[2]);
  EXPECT_THROW(dciso::IndexToPhysical({ 0, 0, 0 }, { 1, 0, 1 }, { { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } }),
               std::invalid_argument);
}
