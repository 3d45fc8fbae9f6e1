// Comparing a render with a reference image, with thresholds as OpenImageIO's
// idiff has them (docs/testing.md):
//   a pixel fails when any channel differs by more than T/255 (--fail T);
//   the image fails when more than P% of its pixels fail (--fail-percent P);
//   --warn / --warn-percent the same for a warning, which prints but passes.
// Differences are in 0..255 units, channel by channel, of RGB8 images.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sp {

// An 8-bit RGB image, top row first (as a PNG stores it).
struct RgbImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
};

struct CompareThresholds {
    double fail = 3.0;          // per channel, in 1/255
    double fail_percent = 0.0;  // of the pixels
    // Unset: the warning threshold is the failing one (a pass with pixels over it warns).
    std::optional<double> warn;
    double warn_percent = 0.0;

    double warnThreshold() const { return warn ? *warn : fail; }
};

enum class CompareVerdict { Pass, Warn, Fail, SizeMismatch };

struct CompareResult {
    CompareVerdict verdict = CompareVerdict::Pass;
    int ref_width = 0, ref_height = 0, width = 0, height = 0;
    int max_diff = 0;            // the largest channel difference, 0..255
    double mean_diff = 0.0;      // mean over every channel of every pixel, 0..255
    long long failing = 0;       // pixels over the fail threshold
    long long warning = 0;       // pixels over the warn threshold
    long long pixels = 0;
    int worst_x = -1, worst_y = -1;  // the first pixel with max_diff (origin top-left); -1 when identical

    double failingPercent() const { return pixels ? 100.0 * double(failing) / double(pixels) : 0.0; }
    double warningPercent() const { return pixels ? 100.0 * double(warning) / double(pixels) : 0.0; }
    bool passed() const { return verdict == CompareVerdict::Pass || verdict == CompareVerdict::Warn; }
};

CompareResult compareImages(const RgbImage& render, const RgbImage& reference, const CompareThresholds& t);

// One line for the terminal: "max 12/255, mean 0.41/255, 37 pixels (0.16%) over 3/255, worst at (120, 44)".
std::string describeComparison(const CompareResult& r, const CompareThresholds& t);

// The difference image: each pixel's largest channel difference d as grey
// min(1, d / (2 T)), so a difference at the threshold T is mid-grey, drawn
// over the render faded to a quarter (where the grey is darker). Pixels over
// the threshold are the bright ones. Same size as `render`; needs equal sizes.
RgbImage differenceImage(const RgbImage& render, const RgbImage& reference, double threshold);

// The share of pixels within the threshold (every channel <= T/255), 0..1.
double shareWithin(const CompareResult& r);

// The grade's share, over the pixels that matter: a pixel counts when the reference or the render
// covers it, that is differs from `background` (the preset drawn without its objects: the clear colour,
// the sky) by more than T/255 in a channel; it is right when the render is within T/255 of the
// reference there. share = right / counted, and 1 when neither image covers a pixel. So an empty
// render (everything discarded) or an all-black one scores 0 against a reference that draws anything,
// however much background the frame has. The three images must have one size.
struct CoveredShare {
    long long counted = 0;  // pixels the reference or the render covers
    long long right = 0;    // of those, the ones within T/255 of the reference
    long long reference_covered = 0;
    double share() const { return counted ? double(right) / double(counted) : 1.0; }
};
CoveredShare coveredShare(const RgbImage& render, const RgbImage& reference, const RgbImage& background, double threshold);

}  // namespace sp
