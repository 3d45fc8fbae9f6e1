// The files a headless render leaves: the PNG (or the PNG on stdout), the
// comparison with its reference, the difference image and, on request, the
// render written as the new reference. Runs on the batch's worker thread
// while the next preset renders: it touches no GL state.
#pragma once

#include <string>

#include "batch/batch_report.h"
#include "batch/image_compare.h"

namespace sp {

// What a PNG path is for: an image this program writes (PNG only, as its name must say), one it may
// also write to stdout ("-"), or a reference it reads (PNG only: a lossy JPEG would fail every pixel).
enum class PngPathUse { Written, WrittenOrStdout, Reference };

// --out's, --diff's and --compare's format: a name ending in .png (any case), or "-" where allowed.
// Throws BadInput ("--out a.jpg: ...").
void checkPngPath(const std::string& option, const std::string& path, PngPathUse use);

// A frame sequence's --out: a pattern with one printf-style integer conversion (%d, %4d, %04d);
// "%%" is a literal percent sign.
bool isFramePattern(const std::string& path);
// The pattern with frame `k` in it; the pattern's text is never handed to printf.
std::string framePath(const std::string& pattern, long long k);

struct OutputRequest {
    std::string out;        // the PNG to write, "-" for stdout, "" for none
    std::string reference;  // compare with this PNG ("" none)
    std::string diff;       // write the difference image here ("" none)
    bool diff_only_when_different = false;  // a batch writes the diffs of the images that differ only
    bool update_reference = false;          // write the render as `reference`
    CompareThresholds thresholds;
};

// What the files came to: status, message, the comparison's figures and the paths, in `result`.
// The exit code this job contributes (0, 2, 3; 1 for a write that failed for the machine's sake).
int writeOutputs(const OutputRequest& request, const RgbImage& image, JobResult& result);

// A PNG file read back for a comparison: RGB8, top row first. Throws BadInput naming the file.
RgbImage readReferencePng(const std::string& path);

}  // namespace sp
