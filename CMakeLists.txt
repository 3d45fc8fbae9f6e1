cmake_minimum_required(VERSION 3.25)
project(shader_playground VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# No path of this machine in the program (debug info, __FILE__): source files are named from the
# project's root, generated ones from the build folder's, as reproducible builds do.
add_compile_options(-ffile-prefix-map=${PROJECT_SOURCE_DIR}/= -ffile-prefix-map=${PROJECT_BINARY_DIR}/=)

# Sanitizer builds (issue #9): SP_SANITIZE=ON builds everything with ASan +
# UBSan (scripts/test.sh runs the suite that way after the normal one);
# SP_FUZZ=ON is the clang libFuzzer build of tests/fuzz (scripts/fuzz.sh).
option(SP_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(SP_SANITIZE OR SP_FUZZ)
  # -O1 -g1, the optimization ASan's authors advise, with line tables enough for its stack traces: the
  # sanitizer build of the whole tree then compiles in about half the time of -O2 -g (CLI11's
  # command_line.cpp: 36 s against 74 s here), which keeps scripts/test.sh under CI's 45 minutes.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(SP_SANITIZER_BUILD=1)
endif()
if(SP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
# Debian's libimgui.a already holds the GLFW and OpenGL3 backends.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(glm REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
# libstb first on every link line: assimp's libdraco bundles its own copy of stb_image and exports
# its symbols, and the library loaded first wins. With draco ahead, every stbi_* call (libstb's own
# included) went to draco's unpatched copy instead of Debian's (seen with LD_DEBUG=bindings;
# tests/unit/hardening_test.cpp checks where stbi_load_from_file comes from).
link_libraries(-Wl,--push-state,--no-as-needed ${STB_LIBRARY} -Wl,--pop-state)

# One library per folder of app/, each declared in its own CMakeLists.txt and linking only the layers
# below it. docs/architecture.md has the order; tests/unit/layering_test.cpp checks every #include and
# every target_link_libraries of app/ against it.
foreach(layer core scene geometry texture io gl platform render inspect batch ui headless window cli)
  add_subdirectory(app/${layer})
endforeach()

# Where the source tree's shaders/, presets/ and assets/ are, for a program run from the build tree:
# a file beside it (io/resource_paths.cpp), never a path compiled in, and never installed.
file(WRITE ${CMAKE_BINARY_DIR}/shader-playground-source "${CMAKE_CURRENT_SOURCE_DIR}\n")

add_executable(playground app/cli/main.cpp)
target_link_libraries(playground PRIVATE sp_cli sp_headless sp_window sp_platform sp_io)

# Installed as shader-playground: a bare `playground` in /usr/bin would clash. The build tree keeps
# its name. The data goes to PREFIX/share/shader-playground, where the program looks beside itself.
install(PROGRAMS $<TARGET_FILE:playground> DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME shader-playground)
# `cmake --install --strip` strips targets only; this copy is a program file, so strip it here.
install(CODE "if(CMAKE_INSTALL_DO_STRIP)
  execute_process(COMMAND ${CMAKE_STRIP} \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/shader-playground\")
endif()")
install(DIRECTORY shaders presets assets DESTINATION ${CMAKE_INSTALL_DATADIR}/shader-playground)
install(FILES packaging/shader-playground.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES packaging/shader-playground.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)
# The documentation the man page and --help point to, the copyright and the changelog (compressed, as
# Debian's policy has it: gzip -9n, no name or time in the header, so the package is reproducible).
set(SP_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/shader-playground)
install(FILES README.md packaging/copyright DESTINATION ${SP_DOC_DIR})
install(DIRECTORY docs/ DESTINATION ${SP_DOC_DIR}/docs)
find_program(GZIP gzip REQUIRED)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/changelog.gz
  COMMAND ${GZIP} -9n -c ${PROJECT_SOURCE_DIR}/packaging/changelog > ${CMAKE_BINARY_DIR}/changelog.gz
  DEPENDS packaging/changelog VERBATIM)
add_custom_target(sp_changelog ALL DEPENDS ${CMAKE_BINARY_DIR}/changelog.gz)
install(FILES ${CMAKE_BINARY_DIR}/changelog.gz DESTINATION ${SP_DOC_DIR})
# The man page, made from --help and --version by Debian's help2man when it is there.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  # Run through a link named shader-playground: help2man names the page after the file it runs.
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/shader-playground.1
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:playground> ${CMAKE_BINARY_DIR}/man/shader-playground
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string ${PROJECT_VERSION}
            --name "a real-time rendering playground for learning the classic pipeline"
            --include ${PROJECT_SOURCE_DIR}/packaging/man_see_also.h2m
            --output ${CMAKE_BINARY_DIR}/shader-playground.1 ${CMAKE_BINARY_DIR}/man/shader-playground
    DEPENDS playground packaging/man_see_also.h2m VERBATIM)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/shader-playground.1.gz
    COMMAND ${GZIP} -9n -c ${CMAKE_BINARY_DIR}/shader-playground.1 > ${CMAKE_BINARY_DIR}/shader-playground.1.gz
    DEPENDS ${CMAKE_BINARY_DIR}/shader-playground.1 VERBATIM)
  add_custom_target(sp_man_page ALL DEPENDS ${CMAKE_BINARY_DIR}/shader-playground.1 ${CMAKE_BINARY_DIR}/shader-playground.1.gz)
  install(FILES ${CMAKE_BINARY_DIR}/shader-playground.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (scripts/setup.sh installs it)")
endif()

# cpack -G DEB: a Debian package of the above, its dependencies found by dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME shader-playground)
set(CPACK_PACKAGE_VENDOR "Shader Playground")
set(CPACK_PACKAGE_CONTACT "Shader Playground maintainers <maintainers@shader-playground.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "real-time rendering playground for learning the classic pipeline")
# The extended description: cpack puts the summary above it and indents each line; an empty line
# separates paragraphs.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "Shader Playground shows a lit 3D scene in a window with panels that
switch flat, Gouraud and Phong shading and tweak lights, fog, toon shading,
texture filters, mipmaps, wrap modes, normal and parallax mapping, while the
GLSL files are edited in any editor and every save shows at once. A pixel
inspector gives each quantity of the lighting formula at a pixel.

The same renderer runs headless (EGL, no display) to render presets to PNG,
compare them with references, write JSON and JUnit reports, split batches
over machines and grade a class's shaders.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
# Loaded at run time (libepoxy opens EGL and GL; the UI font is a file), so dpkg-shlibdeps cannot see them.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl1, libgl1, libgl1-mesa-dri, fonts-dejavu-core")
set(CPACK_STRIP_FILES ON)
include(CPack)

option(SP_BUILD_TESTS "Build the tests" ON)
if(SP_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(SP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(SP_BUILD_BENCH "Build the benchmarks" OFF)
if(SP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
