#include "window/frame_timing.h"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace sp {

void FrameTiming::frameDrawn(bool loading, bool still_loading, bool counts, double ms, const std::string& phase) {
    if (loading && still_loading && counts) {
        load_frame_ms_.push_back(ms);
        if (ms > slowest_) {
            slowest_ = ms;
            slowest_phase_ = phase;
        }
    }
    if (!loading && was_loading_ && !load_frame_ms_.empty()) {
        std::sort(load_frame_ms_.begin(), load_frame_ms_.end());
        std::fprintf(stderr, "load finished: %zu frames drawn during it, median %.1f ms, max %.1f ms (%s)\n",
                     load_frame_ms_.size(), load_frame_ms_[load_frame_ms_.size() / 2], load_frame_ms_.back(),
                     slowest_phase_.c_str());
        load_frame_ms_.clear();
        slowest_ = 0.0;
    }
    was_loading_ = loading;
}

void FrameTiming::swapped(uint64_t frame) {
    if (!log_swaps_) return;
    const auto t = std::chrono::steady_clock::now();
    if (frame >= 10) swap_intervals_.push_back(std::chrono::duration<double, std::milli>(t - last_swap_).count());
    last_swap_ = t;
}

void FrameTiming::report() const {
    if (!log_swaps_ || swap_intervals_.empty()) return;
    std::vector<double> sorted = swap_intervals_;
    std::sort(sorted.begin(), sorted.end());
    std::cout << "frame-time-median-ms: " << sorted[sorted.size() / 2] << " over " << sorted.size() << " frames"
              << std::endl;
    std::cout << "frame-time-slowest-ms: " << sorted.back() << std::endl;
}

}  // namespace sp
