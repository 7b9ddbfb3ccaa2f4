// Replays the fuzz corpus and every regression input with the normal (gcc) build, so a
// crash the fuzzer once found stays fixed even where clang's libFuzzer is not built:
// - the valid seeds (v-*) apply in order to one world without an error, the invalid ones
//   (x-*) are rejected and leave the world's hash unchanged, handshakes (h-*) change nothing;
// - every prefix of every seed (truncated frames) is handled without crashing, and a
//   rejected prefix changes nothing;
// - every file under regressions/ (crash inputs the fuzzer found, kept there for good, see
//   its README) goes through the fuzzer's own entry point.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "viewer/net/fuzz_entry.h"
#include "viewer/world/world.h"

namespace nb::viewer {
namespace {

namespace fs = std::filesystem;

struct Input {
    std::string name;
    std::vector<std::uint8_t> bytes;
};

// Every file under `dir`, subfolders included, but the README.
std::vector<Input> readDir(const fs::path& dir) {
    std::vector<Input> inputs;
    if (!fs::exists(dir))
        return inputs;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
        if (!e.is_regular_file() || e.path().filename() == "README.md")
            continue;
        std::ifstream in(e.path(), std::ios::binary);
        Input input{fs::relative(e.path(), dir).string(),
                    std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {})};
        inputs.push_back(std::move(input));
    }
    std::sort(inputs.begin(), inputs.end(),
              [](const Input& a, const Input& b) { return a.name < b.name; });
    return inputs;
}

const fs::path kFuzzDir = NB_FUZZ_DIR;

TEST(FuzzCorpusTest, ValidSeedsApplyInOrderAndInvalidOnesChangeNothing) {
    const std::vector<Input> seeds = readDir(kFuzzDir / "corpus");
    ASSERT_GE(seeds.size(), 20u) << "the seed corpus is missing";
    World world;
    world.clientConnected(ClientInstance{1}, "corpus");
    int valid = 0, invalid = 0;
    for (const Input& seed : seeds) {
        const std::uint64_t before = world.hash();
        const CommandResult result = net::processFrame(seed.bytes, world);
        if (seed.name.rfind("v-", 0) == 0) {
            EXPECT_FALSE(result.has_value())
                << seed.name << " was rejected: " << result->field << ": " << result->message;
            ++valid;
        } else if (seed.name.rfind("h-", 0) == 0) {
            EXPECT_EQ(world.hash(), before) << seed.name << " changed the world";
        } else {
            EXPECT_TRUE(result.has_value()) << seed.name << " was accepted";
            EXPECT_EQ(world.hash(), before) << seed.name << " changed the world";
            ++invalid;
        }
    }
    EXPECT_GT(valid, 10);
    EXPECT_GT(invalid, 10);
    EXPECT_GE(world.entityCount(), 2u);
}

TEST(FuzzCorpusTest, TruncatedSeedsAreHandledAndChangeNothingWhenRejected) {
    const std::vector<Input> seeds = readDir(kFuzzDir / "corpus");
    ASSERT_FALSE(seeds.empty());
    // Each prefix is tried against a world that holds the valid seeds before it, so
    // truncated diffs meet the meshes they refer to.
    World world;
    world.clientConnected(ClientInstance{1}, "corpus");
    for (const Input& seed : seeds) {
        const std::size_t step = std::max<std::size_t>(1, seed.bytes.size() / 64);
        for (std::size_t n = 0; n < seed.bytes.size(); n += step) {
            const std::uint64_t before = world.hash();
            const std::span<const std::uint8_t> prefix(seed.bytes.data(), n);
            if (net::processFrame(prefix, world).has_value()) {
                ASSERT_EQ(world.hash(), before) << seed.name << " cut at " << n;
            } else {
                // A prefix may happen to be a valid message; then it is applied. Undo
                // nothing: later prefixes meet that world, which is fine for a crash test.
            }
        }
        (void)net::processFrame(seed.bytes, world);
    }
}

TEST(FuzzRegressionTest, EveryRegressionInputPassesTheFuzzEntry) {
    // The folder is committed with its README even while it holds no input, so a wrong
    // path fails here instead of replaying nothing.
    ASSERT_TRUE(fs::exists(kFuzzDir / "regressions" / "README.md")) << kFuzzDir / "regressions"
                                                                    << " is missing";
    const std::vector<Input> inputs = readDir(kFuzzDir / "regressions");
    RecordProperty("regression_inputs", static_cast<int>(inputs.size()));
    for (const Input& input : inputs) {
        SCOPED_TRACE(input.name);
        // Aborts (and fails the test) on a broken invariant, as under the fuzzer.
        net::processFrameForFuzzing(input.bytes);
        World world;
        world.clientConnected(ClientInstance{1}, "regression");
        const std::uint64_t before = world.hash();
        if (net::processFrame(input.bytes, world).has_value()) {
            EXPECT_EQ(world.hash(), before);
        }
    }
    // The corpus goes through the same entry, as the fuzzer starts with it.
    for (const Input& seed : readDir(kFuzzDir / "corpus"))
        net::processFrameForFuzzing(seed.bytes);
}

}  // namespace
}  // namespace nb::viewer
