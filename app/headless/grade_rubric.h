// The grader's rubric (--reference): one preset worth 100, or a TOML of [[tests]], each a preset with a
// name, a weight and its own thresholds (headless/grader.h shows the format).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "batch/image_compare.h"

namespace sp {

// A reference, rubric or submission folder the grader cannot use: what() names it (exit 2).
struct GradeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One graded preset.
struct RubricTest {
    std::string name;
    std::string preset;
    double weight = 100.0;
    CompareThresholds thresholds;
};

// The tests of `reference` (a rubric, or one preset), each threshold defaulting to `thresholds`.
// Throws GradeError naming the file, line and key.
std::vector<RubricTest> readRubric(const std::string& reference, const CompareThresholds& thresholds);

}  // namespace sp
