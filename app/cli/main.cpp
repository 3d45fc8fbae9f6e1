// shader-playground: the command line (cli/command_line.h) chooses the front end.
#include "cli/command_line.h"
#include "io/model_loader.h"
#include "platform/allocator_tuning.h"

int main(int argc, char** argv) {
    // A model import's child process (io/model_loader.h): nothing of the program starts.
    if (sp::isImportChildInvocation(argc, argv)) return sp::runImportChild(argc, argv);
    // Model imports start this executable afresh instead of forking this process.
    sp::useImportChildProgram("/proc/self/exe");
    // Before any allocation of the driver's: see platform/allocator_tuning.h.
    sp::tuneAllocatorForSoftwareGl();
    return sp::runCommandLine(argc, argv);
}
