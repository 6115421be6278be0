// Internal: split [0, n) into `threads` contiguous chunks and run fn(begin, end) on each, the
// first on the calling thread. Chunks are disjoint, so results written by index are
// deterministic whatever the thread count.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace texstitch::internal {

template <class F>
void parallel_for(int threads, std::size_t n, std::size_t min_chunk, F&& fn) {
    const std::size_t chunks = std::max<std::size_t>(
        1, std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)),
                                 n / std::max<std::size_t>(min_chunk, 1)));
    if (chunks <= 1) {
        fn(std::size_t{0}, n);
        return;
    }
    std::vector<std::thread> pool;
    pool.reserve(chunks - 1);
    for (std::size_t c = 1; c < chunks; ++c)
        pool.emplace_back([&, c] { fn(n * c / chunks, n * (c + 1) / chunks); });
    fn(std::size_t{0}, n / chunks);
    for (std::thread& t : pool) t.join();
}

}  // namespace texstitch::internal
