// Internal: the stitch module's one threading helper. Every parallel loop of the module (face
// setup, the texel bands, the depth map's rows) splits its range here, so a reader finds the
// whole threading model in this file: no pool, no shared state, contiguous disjoint chunks, the
// first on the calling thread, all joined before the call returns. Results written by index are
// deterministic whatever the thread count.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace texstitch::internal {

// How many chunks [0, n) is split into: one per thread (at least one thread), but no chunk
// shorter than min_chunk items (min_chunk 0 counts as 1), and at least one chunk.
inline std::size_t chunk_count(int threads, std::size_t n, std::size_t min_chunk) {
    return std::max<std::size_t>(
        1, std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)),
                                 n / std::max<std::size_t>(min_chunk, 1)));
}

// Calls fn(chunk, begin, end) for chunk = 0 .. chunk_count(threads, n, min_chunk) - 1, where
// chunk c covers [n * c / chunks, n * (c + 1) / chunks). Chunk 0 runs on the calling thread, the
// others on threads of their own; returns when all are done. fn must be safe to run concurrently
// on disjoint chunks.
template <class F>
void parallel_chunks(int threads, std::size_t n, std::size_t min_chunk, F&& fn) {
    const std::size_t chunks = chunk_count(threads, n, min_chunk);
    if (chunks <= 1) {
        fn(std::size_t{0}, std::size_t{0}, n);
        return;
    }
    std::vector<std::thread> pool;
    pool.reserve(chunks - 1);
    for (std::size_t c = 1; c < chunks; ++c)
        pool.emplace_back([&, c] { fn(c, n * c / chunks, n * (c + 1) / chunks); });
    fn(std::size_t{0}, std::size_t{0}, n / chunks);
    for (std::thread& t : pool) t.join();
}

// The same without the chunk index: fn(begin, end).
template <class F>
void parallel_for(int threads, std::size_t n, std::size_t min_chunk, F&& fn) {
    parallel_chunks(threads, n, min_chunk,
                    [&](std::size_t, std::size_t begin, std::size_t end) { fn(begin, end); });
}

}  // namespace texstitch::internal
