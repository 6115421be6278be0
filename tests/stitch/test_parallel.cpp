// The stitch module's threading helper (parallel.h): how a range is split, and that every item is
// visited once.
#include <gtest/gtest.h>

#include <atomic>
#include <utility>
#include <vector>

#include "parallel.h"

namespace texstitch {
namespace {

using Chunks = std::vector<std::pair<std::size_t, std::size_t>>;

// The chunks parallel_chunks hands out, by chunk index.
Chunks chunks_of(int threads, std::size_t n, std::size_t min_chunk) {
    Chunks out(internal::chunk_count(threads, n, min_chunk));
    internal::parallel_chunks(threads, n, min_chunk,
                              [&](std::size_t c, std::size_t begin, std::size_t end) {
                                  out[c] = {begin, end};
                              });
    return out;
}

TEST(parallel, a_range_is_split_into_contiguous_chunks_one_per_thread) {
    EXPECT_EQ(chunks_of(3, 10, 1), (Chunks{{0, 3}, {3, 6}, {6, 10}}));
    EXPECT_EQ(chunks_of(8, 3, 1), (Chunks{{0, 1}, {1, 2}, {2, 3}}));
}

TEST(parallel, no_chunk_is_shorter_than_the_minimum_and_there_is_always_one) {
    EXPECT_EQ(chunks_of(4, 10, 4), (Chunks{{0, 5}, {5, 10}}));
    EXPECT_EQ(chunks_of(4, 10, 64), (Chunks{{0, 10}}));
    EXPECT_EQ(chunks_of(0, 10, 1), (Chunks{{0, 10}}));
    EXPECT_EQ(chunks_of(4, 0, 1), (Chunks{{0, 0}}));
}

TEST(parallel, parallel_for_visits_every_item_exactly_once) {
    std::vector<std::atomic<int>> visits(1000);
    internal::parallel_for(4, visits.size(), 10, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) ++visits[i];
    });
    for (std::size_t i = 0; i < visits.size(); ++i) ASSERT_EQ(visits[i].load(), 1) << i;
}

}  // namespace
}  // namespace texstitch
