// --grade STUDENTS --reference PRESET.toml: a teacher's check of a class's
// shaders. The reference preset is rendered as it is, then once per student
// with the student's files in place of the shader files it uses (the custom
// shaders it names, looked up in the student's folder by path, then by file
// name; and any file named as one of shaders/, such as phong.frag). Each
// render is compared with the reference: score = weight x the share of the
// covered pixels (those the reference or the render draws over the background)
// within the threshold (every channel within --fail T/255). A rubric TOML
// grades several presets with weights:
//     [[tests]]
//     name = "highlight"        # optional; the preset's file name
//     preset = "phong.toml"     # relative to the rubric
//     weight = 60               # max_score; default 100
//     fail = 3                  # optional: this test's threshold
// Every render runs in a child process with a time limit, so a student shader
// that does not compile, loops forever or crashes the driver scores 0 with the
// message and the batch goes on. Written: OUT/<student>/results.json in the
// format of Gradescope's autograder ({"score", "tests": [{"name", "score",
// "max_score", "output"}]}), each render and its difference image beside it,
// OUT/grades.csv, and --report (JSON or JUnit XML) of every student's tests.
// Submissions are graded from a sandboxed copy; docs/testing.md, "Grading",
// gives the sandbox, the score and the layout of OUT (grader.cpp too).
#pragma once

#include <string>
#include <vector>

#include "batch/image_compare.h"
#include "io/resource_paths.h"

namespace sp {

struct GradeOptions {
    std::string students;   // a folder of submissions (one subfolder each), or one submission
    std::string reference;  // a preset, or a rubric of [[tests]]
    std::string out_dir = "grades";
    std::string report;     // --report FILE.json | FILE.xml
    std::string gradescope;  // one submission: its results.json also here
    CompareThresholds thresholds;
    double timeout_seconds = 20.0;  // per render
    std::vector<std::string> overrides;  // --set, for every render
    int width = 0, height = 0;
};

// Exit code: 0 when every submission was graded (whatever it scored), 2 for a bad reference, rubric or
// folder, 1 for an environment fault.
int runGrader(const GradeOptions& options, const ResourceDirs& dirs);

}  // namespace sp
