#include "io/load_progress.h"

namespace sp {

const char* toString(LoadPhase phase) {
    switch (phase) {
        case LoadPhase::Read: return "read";
        case LoadPhase::Import: return "import";
        case LoadPhase::Normals: return "normals";
        case LoadPhase::Tangents: return "tangents";
        case LoadPhase::Inspect: return "inspect";
        case LoadPhase::Upload: return "upload";
        case LoadPhase::Done: return "done";
    }
    return "";
}

}  // namespace sp
