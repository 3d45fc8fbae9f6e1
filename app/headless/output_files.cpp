#include "headless/output_files.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/file_names.h"
#include "headless/preset_render.h"
#include "io/image_loader.h"
#include "io/png_writer.h"

namespace sp {

namespace fs = std::filesystem;

void checkPngPath(const std::string& option, const std::string& path, PngPathUse use) {
    if (path == "-" && use == PngPathUse::WrittenOrStdout) return;
    const std::string ext = lowerExtension(path);
    if (ext == ".png") return;
    if (use == PngPathUse::Reference)
        throw BadInput(option + " " + path + ": a reference is a PNG image, so its name must end in .png" +
                       (ext.empty() ? std::string()
                                    : "; " + ext + " is not read (references must be lossless, as this program writes "
                                                   "them with --update-references)"));
    throw BadInput(option + " " + path + ": the image is written as PNG, so its name must end in .png" +
                   (use == PngPathUse::WrittenOrStdout ? " (or be - for stdout)" : "") +
                   (ext.empty() ? std::string() : "; " + ext + " is not a format this program writes"));
}

namespace {
// The one integer conversion of a pattern: where it starts and ends, and its width and zero fill.
struct Conversion {
    size_t begin = std::string::npos, end = 0;
    int width = 0;
    bool zero = false;
};

// nullopt-like: begin == npos when there is none or more than one, or another conversion.
Conversion findConversion(const std::string& p) {
    Conversion found;
    int count = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        if (p[i] != '%') continue;
        if (i + 1 < p.size() && p[i + 1] == '%') {
            ++i;
            continue;
        }
        size_t j = i + 1;
        Conversion c;
        c.begin = i;
        if (j < p.size() && p[j] == '0') {
            c.zero = true;
            ++j;
        }
        while (j < p.size() && std::isdigit((unsigned char)p[j]) && c.width < 100) c.width = c.width * 10 + (p[j++] - '0');
        if (j >= p.size() || p[j] != 'd' || c.width >= 100) return Conversion{};
        c.end = j + 1;
        found = c;
        ++count;
        i = j;
    }
    return count == 1 ? found : Conversion{};
}
}  // namespace

bool isFramePattern(const std::string& path) { return findConversion(path).begin != std::string::npos; }

std::string framePath(const std::string& pattern, long long k) {
    const Conversion c = findConversion(pattern);
    std::string number = std::to_string(k);
    if (int(number.size()) < c.width) number.insert(0, size_t(c.width) - number.size(), c.zero ? '0' : ' ');
    std::string out;
    for (size_t i = 0; i < pattern.size(); ++i) {
        if (i == c.begin) {
            out += number;
            i = c.end - 1;
        } else if (pattern[i] == '%' && i + 1 < pattern.size() && pattern[i + 1] == '%') {
            out += '%';
            ++i;
        } else {
            out += pattern[i];
        }
    }
    return out;
}

RgbImage readReferencePng(const std::string& path) {
    Image img;
    try {
        img = loadImageFile(path, ImageRows::TopDown);
    } catch (const std::exception& e) {
        throw BadInput(std::string("reference ") + e.what());
    }
    if (img.isHdr()) throw BadInput("reference " + path + ": an HDR image; references are 8-bit PNGs");
    RgbImage out{img.width, img.height, std::vector<uint8_t>(size_t(img.width) * size_t(img.height) * 3)};
    for (size_t p = 0; p < size_t(img.width) * size_t(img.height); ++p)
        for (int c = 0; c < 3; ++c) out.rgb[p * 3 + size_t(c)] = img.rgba[p * 4 + size_t(c)];
    return out;
}

namespace {
void writeStdout(const std::string& bytes) {
    const char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(1, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw WriteFailed(std::string("--out -: cannot write to standard output: ") +
                                      (n < 0 ? std::strerror(errno) : "nothing written"));
        p += n;
        left -= size_t(n);
    }
}

void createParent(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    if (parent.empty()) return;
    std::error_code ec;
    fs::create_directories(parent, ec);
}
}  // namespace

namespace {
// A reference of another size is told from its header: an 8192x8192 16-bit PNG is not decoded (1.1 GB
// and 15 s) only to find the size differs. True (and `result` says so) when the sizes differ.
bool sizeMismatchFromHeader(const OutputRequest& req, const RgbImage& image, JobResult& result) {
    const auto header = imageFileSize(req.reference);
    if (!header || (header->first == image.width && header->second == image.height)) return false;
    CompareResult c;
    c.verdict = CompareVerdict::SizeMismatch;
    c.width = image.width;
    c.height = image.height;
    c.ref_width = int(std::min(header->first, (long long)1 << 30));
    c.ref_height = int(std::min(header->second, (long long)1 << 30));
    result.compare = c;
    result.message = describeComparison(c, req.thresholds);
    result.status = JobStatus::Failed;
    return true;
}
}  // namespace

int writeOutputs(const OutputRequest& req, const RgbImage& image, JobResult& result) {
    int code = 0;
    try {
        if (!req.out.empty()) {
            if (req.out == "-") {
                writeStdout(encodePng(image.width, image.height, image.rgb));
            } else {
                createParent(req.out);
                writePng(req.out, image.width, image.height, image.rgb);
                result.output = req.out;
            }
        }
        if (!req.reference.empty()) {
            result.reference = req.reference;
            std::error_code ec;
            const bool exists = fs::exists(req.reference, ec);
            if (exists && !req.update_reference && sizeMismatchFromHeader(req, image, result)) return 2;
            if (exists) {
                const RgbImage ref = readReferencePng(req.reference);
                const CompareResult c = compareImages(image, ref, req.thresholds);
                result.compare = c;
                result.message = describeComparison(c, req.thresholds);
                result.warning = c.verdict == CompareVerdict::Warn;
                if (c.verdict == CompareVerdict::SizeMismatch) {
                    result.status = JobStatus::Failed;
                    code = 2;
                } else if (c.verdict == CompareVerdict::Fail) {
                    result.status = JobStatus::Failed;
                    code = 3;
                }
                const bool differs = c.max_diff > 0;
                if (!req.diff.empty() && c.verdict != CompareVerdict::SizeMismatch &&
                    (differs || !req.diff_only_when_different)) {
                    const RgbImage d = differenceImage(image, ref, req.thresholds.fail);
                    createParent(req.diff);
                    writePng(req.diff, d.width, d.height, d.rgb);
                    result.diff = req.diff;
                }
            } else if (!req.update_reference) {
                result.status = JobStatus::Error;
                result.message = "no reference " + req.reference + " (--update-references writes it)";
                return 2;
            }
            if (req.update_reference) {
                createParent(req.reference);
                writePng(req.reference, image.width, image.height, image.rgb);
                result.reference_updated = true;
                // The new reference is the render: what is recorded is a pass.
                result.status = JobStatus::Ok;
                code = 0;
                result.message = (exists ? "reference updated; was " + result.message : "reference written");
            }
        }
    } catch (const BadInput& e) {
        result.status = JobStatus::Error;
        result.message = e.what();
        return 2;
    } catch (const WriteRefused& e) {
        result.status = JobStatus::Error;
        result.message = std::string("cannot write ") + e.what();
        return 2;
    } catch (const WriteFailed& e) {
        result.status = JobStatus::Error;
        result.message = e.what();
        return 1;
    } catch (const std::exception& e) {
        result.status = JobStatus::Error;
        result.message = e.what();
        return 2;
    }
    return code;
}

}  // namespace sp
