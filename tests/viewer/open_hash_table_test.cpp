// OpenHashTable against std::unordered_map: inserts, lookups, erases with tombstones,
// growth, reserve, shrinking, adopted storage and colliding hashes.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <unordered_map>

#include "viewer/world/open_hash_table.h"

namespace nb::viewer {
namespace {

struct Pair {
    std::uint32_t key = 0;
    std::uint32_t value = 0;
};

// Key 0xFFFFFFFF marks a free position, 0xFFFFFFFE a removed one.
struct PairTraits {
    static constexpr std::size_t kMaxLoadPercent = 75;
    static Pair empty() { return {0xFFFFFFFFu, 0}; }
    static Pair tombstone() { return {0xFFFFFFFEu, 0}; }
    static bool isEmpty(const Pair& p) { return p.key == 0xFFFFFFFFu; }
    static bool isTombstone(const Pair& p) { return p.key == 0xFFFFFFFEu; }
};

using Table = OpenHashTable<Pair, PairTraits>;

// A hash that sends every key to a few homes, so probes run long and wrap around.
struct Hashing {
    bool colliding = false;
    std::uint64_t operator()(std::uint32_t key) const {
        return colliding ? mixHash(key % 3) : mixHash(key);
    }
};

struct Model {
    Table table;
    Hashing hash;
    auto hashOf() const {
        return [h = hash](const Pair& p) { return h(p.key); };
    }
    const Pair* find(std::uint32_t key) const {
        return table.find(hash(key), [key](const Pair& p) { return p.key == key; });
    }
    bool insertUnique(std::uint32_t key, std::uint32_t value) {
        return table.insertUnique(
            hash(key), Pair{key, value}, [key](const Pair& p) { return p.key == key; }, hashOf());
    }
    bool erase(std::uint32_t key) {
        return table.erase(hash(key), [key](const Pair& p) { return p.key == key; });
    }
};

class OpenHashTableTest : public ::testing::TestWithParam<bool> {};

TEST_P(OpenHashTableTest, AgreesWithUnorderedMap) {
    Model model;
    model.hash.colliding = GetParam();
    std::unordered_map<std::uint32_t, std::uint32_t> reference;
    std::mt19937 random(7);
    const std::uint32_t keys = GetParam() ? 200 : 5000;
    for (int step = 0; step < 20000; ++step) {
        const std::uint32_t key = random() % keys;
        switch (random() % 3) {
            case 0: {
                const bool inserted = model.insertUnique(key, std::uint32_t(step));
                EXPECT_EQ(inserted, reference.emplace(key, std::uint32_t(step)).second);
                break;
            }
            case 1:
                EXPECT_EQ(model.erase(key), reference.erase(key) == 1);
                break;
            default: {
                const Pair* found = model.find(key);
                const auto it = reference.find(key);
                ASSERT_EQ(found != nullptr, it != reference.end()) << "key " << key;
                if (found) {
                    EXPECT_EQ(found->value, it->second);
                }
            }
        }
        ASSERT_EQ(model.table.size(), reference.size());
    }
    for (const auto& [key, value] : reference) {
        const Pair* found = model.find(key);
        ASSERT_NE(found, nullptr);
        EXPECT_EQ(found->value, value);
    }
}

INSTANTIATE_TEST_SUITE_P(Hashes, OpenHashTableTest, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Colliding" : "Spread"; });

TEST(OpenHashTable, EmptyTableFindsAndErasesNothing) {
    Model model;
    EXPECT_EQ(model.find(1), nullptr);
    EXPECT_FALSE(model.erase(1));
    EXPECT_EQ(model.table.size(), 0u);
    EXPECT_EQ(model.table.memoryBytes(), 0u);
}

TEST(OpenHashTable, InsertReusesTombstones) {
    Model model;
    for (std::uint32_t k = 0; k < 10; ++k) {
        model.table.insert(model.hash(k), Pair{k, k}, model.hashOf());
    }
    const std::size_t capacity = model.table.capacity();
    // Erasing and inserting again many times stays within the table: tombstones are
    // reused (or dropped by a rehash of the same size), never accumulated.
    for (int round = 0; round < 1000; ++round) {
        ASSERT_TRUE(model.erase(3));
        model.table.insert(model.hash(3), Pair{3, std::uint32_t(round)}, model.hashOf());
    }
    EXPECT_EQ(model.table.size(), 10u);
    EXPECT_LE(model.table.capacity(), 2 * capacity);
    ASSERT_NE(model.find(3), nullptr);
    EXPECT_EQ(model.find(3)->value, 999u);
}

TEST(OpenHashTable, ReserveAvoidsRehashingAndShrinkGivesBack) {
    Model model;
    model.table.reserve(1000, model.hashOf());
    const std::size_t reserved = model.table.capacity();
    EXPECT_GE(reserved * 3, 1000u * 4);
    for (std::uint32_t k = 0; k < 1000; ++k) {
        ASSERT_TRUE(model.insertUnique(k, k));
    }
    EXPECT_EQ(model.table.capacity(), reserved);
    for (std::uint32_t k = 0; k < 990; ++k) {
        ASSERT_TRUE(model.erase(k));
    }
    model.table.shrinkToFit(model.hashOf());
    EXPECT_LT(model.table.capacity(), reserved / 10);
    for (std::uint32_t k = 990; k < 1000; ++k) {
        ASSERT_NE(model.find(k), nullptr);
        EXPECT_EQ(model.find(k)->value, k);
    }
    model.table.clear();
    EXPECT_EQ(model.table.size(), 0u);
    EXPECT_EQ(model.find(995), nullptr);
}

// A set of 64-bit keys without erase, on storage handed in and back (as the validation
// keeps one buffer for all the chunks of an update).
struct KeyTraits {
    static constexpr std::size_t kMaxLoadPercent = 50;
    static std::uint64_t empty() { return 0; }
    static bool isEmpty(std::uint64_t stored) { return stored == 0; }
    static bool isTombstone(std::uint64_t) { return false; }
};

TEST(OpenHashTable, AdoptsAndReleasesStorage) {
    auto hashOf = [](std::uint64_t stored) { return mixHash(stored); };
    std::vector<std::uint64_t> storage;
    storage.reserve(4096);
    const std::uint64_t* memory = storage.data();
    OpenHashTable<std::uint64_t, KeyTraits> set(std::move(storage));
    set.reserve(100, hashOf);
    for (std::uint64_t k = 1; k <= 100; ++k) {
        ASSERT_TRUE(set.insertUnique(
            mixHash(k), k, [k](std::uint64_t s) { return s == k; }, hashOf));
        ASSERT_FALSE(set.insertUnique(
            mixHash(k), k, [k](std::uint64_t s) { return s == k; }, hashOf));
    }
    EXPECT_EQ(set.size(), 100u);
    storage = set.release();
    EXPECT_EQ(storage.data(), memory);  // reserved in place, never reallocated
    EXPECT_EQ(set.size(), 0u);
}

// Inserts rehash O(log n) times at any load limit (a table at 50 % once grew by two
// entries per rehash).
TEST(OpenHashTable, GrowsGeometrically) {
    auto hashOf = [](std::uint64_t stored) { return mixHash(stored); };
    OpenHashTable<std::uint64_t, KeyTraits> set;
    std::size_t rehashes = 0, capacity = 0;
    for (std::uint64_t k = 1; k <= 100000; ++k) {
        ASSERT_TRUE(set.insertUnique(
            mixHash(k), k, [k](std::uint64_t s) { return s == k; }, hashOf));
        if (set.capacity() != capacity) {
            capacity = set.capacity();
            ++rehashes;
        }
    }
    EXPECT_LE(rehashes, 30u);  // 1.5x per rehash at 50 %: about 22
    EXPECT_LE(set.capacity(), 100000u * 4);
}

}  // namespace
}  // namespace nb::viewer
