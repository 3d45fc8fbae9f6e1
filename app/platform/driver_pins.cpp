#include "platform/driver_pins.h"

#ifdef SP_SANITIZER_BUILD
#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>
#endif

namespace sp {

void pinGlDriverModules() {
#ifdef SP_SANITIZER_BUILD
    std::vector<std::string> names;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* out) {
            const std::string name = info->dlpi_name ? info->dlpi_name : "";
            for (const char* part : {"/dri/", "libgallium", "libLLVM", "libEGL_mesa", "libGLX_mesa", "libglapi"})
                if (name.find(part) != std::string::npos) static_cast<std::vector<std::string>*>(out)->push_back(name);
            return 0;
        },
        &names);
    // RTLD_NOLOAD: only what is loaded already; RTLD_NODELETE: never unmapped by a later dlclose.
    for (const std::string& n : names) dlopen(n.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

}  // namespace sp
