#include "batch/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sp {

CompareResult compareImages(const RgbImage& render, const RgbImage& reference, const CompareThresholds& t) {
    CompareResult r;
    r.width = render.width;
    r.height = render.height;
    r.ref_width = reference.width;
    r.ref_height = reference.height;
    if (render.width != reference.width || render.height != reference.height) {
        r.verdict = CompareVerdict::SizeMismatch;
        return r;
    }
    r.pixels = (long long)render.width * render.height;
    const double warn = t.warnThreshold();
    unsigned long long sum = 0;
    for (long long p = 0; p < r.pixels; ++p) {
        const size_t at = size_t(p) * 3;
        int d = 0;
        for (int c = 0; c < 3; ++c) {
            const int dc = std::abs(int(render.rgb[at + c]) - int(reference.rgb[at + c]));
            sum += unsigned(dc);
            d = std::max(d, dc);
        }
        if (d > r.max_diff) {
            r.max_diff = d;
            r.worst_x = int(p % render.width);
            r.worst_y = int(p / render.width);
        }
        if (double(d) > t.fail) ++r.failing;
        if (double(d) > warn) ++r.warning;
    }
    r.mean_diff = r.pixels ? double(sum) / double(r.pixels * 3) : 0.0;
    if (r.failingPercent() > t.fail_percent) r.verdict = CompareVerdict::Fail;
    else if (r.warning > 0 && r.warningPercent() > t.warn_percent) r.verdict = CompareVerdict::Warn;
    return r;
}

std::string describeComparison(const CompareResult& r, const CompareThresholds& t) {
    char line[320];
    if (r.verdict == CompareVerdict::SizeMismatch) {
        std::snprintf(line, sizeof line, "the render is %dx%d but the reference is %dx%d", r.width, r.height,
                      r.ref_width, r.ref_height);
        return line;
    }
    int n = std::snprintf(line, sizeof line, "max %d/255, mean %.3f/255, %lld pixel%s (%.3f%%) over %g/255", r.max_diff,
                          r.mean_diff, r.failing, r.failing == 1 ? "" : "s", r.failingPercent(), t.fail);
    if (r.worst_x >= 0 && n > 0 && size_t(n) < sizeof line)
        std::snprintf(line + n, sizeof line - size_t(n), ", worst at (%d, %d)", r.worst_x, r.worst_y);
    return line;
}

RgbImage differenceImage(const RgbImage& render, const RgbImage& reference, double threshold) {
    RgbImage out{render.width, render.height, std::vector<uint8_t>(render.rgb.size())};
    // T = 0 (exact): any difference is white.
    const double scale = threshold > 0.0 ? 1.0 / (2.0 * threshold) : 1e9;
    const size_t n = size_t(render.width) * size_t(render.height);
    for (size_t p = 0; p < n; ++p) {
        const size_t at = p * 3;
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(render.rgb[at + c]) - int(reference.rgb[at + c])));
        const double grey = d == 0 ? 0.0 : std::min(1.0, double(d) * scale);
        for (int c = 0; c < 3; ++c) {
            const double faded = 0.25 * double(render.rgb[at + c]) / 255.0;
            out.rgb[at + c] = uint8_t(std::lround(255.0 * std::max(faded, grey)));
        }
    }
    return out;
}

namespace {
int channelDifference(const RgbImage& a, const RgbImage& b, size_t at) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgb[at + c]) - int(b.rgb[at + c])));
    return d;
}
}  // namespace

CoveredShare coveredShare(const RgbImage& render, const RgbImage& reference, const RgbImage& background, double threshold) {
    CoveredShare s;
    const size_t n = size_t(render.width) * size_t(render.height);
    if (reference.rgb.size() != render.rgb.size() || background.rgb.size() != render.rgb.size() || render.rgb.size() != n * 3)
        return s;
    for (size_t p = 0; p < n; ++p) {
        const size_t at = p * 3;
        const bool reference_covers = double(channelDifference(reference, background, at)) > threshold;
        const bool render_covers = double(channelDifference(render, background, at)) > threshold;
        if (!reference_covers && !render_covers) continue;
        ++s.counted;
        s.reference_covered += reference_covers ? 1 : 0;
        if (double(channelDifference(render, reference, at)) <= threshold) ++s.right;
    }
    return s;
}

double shareWithin(const CompareResult& r) {
    if (r.verdict == CompareVerdict::SizeMismatch || r.pixels == 0) return 0.0;
    return double(r.pixels - r.failing) / double(r.pixels);
}

}  // namespace sp
