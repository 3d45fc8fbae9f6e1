// The window's own frame-time records: the frames drawn while a model loads (said when the load is done:
// the models issue's bound is 50 ms) and, for --log-frame-times, the intervals between swaps.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace sp {

class FrameTiming {
public:
    explicit FrameTiming(bool log_swaps) : log_swaps_(log_swaps) {}
    // Once a frame, after drawing: `loading` whether a load was under way when the frame began, `still_loading`
    // whether it still is (the frame that shows the new mesh is not a loading frame), `ms` the frame's time.
    void frameDrawn(bool loading, bool still_loading, bool counts, double ms, const std::string& phase);
    void swapped(uint64_t frame);
    // On closing: the median interval between swaps, then the slowest, on stdout (bench/window_bench.sh
    // reads them).
    void report() const;

private:
    bool log_swaps_ = false;
    std::vector<double> load_frame_ms_;
    double slowest_ = 0.0;
    std::string slowest_phase_;  // the load's phase during the slowest frame
    bool was_loading_ = false;
    std::vector<double> swap_intervals_;
    std::chrono::steady_clock::time_point last_swap_;
};

}  // namespace sp
