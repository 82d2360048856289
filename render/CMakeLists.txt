# ovoid_render: the headless renderer. Context providers are built when their libraries are found
# (OSMesa: libosmesa6-dev; EGL: libegl-dev + libgl1-mesa-dri), at least one is required; the
# provider is chosen at run time ($OVOID_GL_CONTEXT or RenderOptions::provider). GL entry points
# are resolved through the context (render/gl_functions.h): no libGL is linked. The providers'
# libraries are not linked either, only their headers are used: each is dlopen'ed by its soname when
# its first context is created (render/shared_library.h), so `ovoid check` never loads Mesa.
set(OVOID_OSMESA_LIBRARY "libOSMesa.so.8" CACHE STRING "OSMesa library dlopen'ed by the renderer")
set(OVOID_EGL_LIBRARY "libEGL.so.1" CACHE STRING "EGL library dlopen'ed by the renderer")
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_path(OVOID_GLCOREARB_DIR GL/glcorearb.h)
if(NOT OVOID_GLCOREARB_DIR)
  message(FATAL_ERROR "render: <GL/glcorearb.h> not found (Debian: libgl-dev)")
endif()
if(NOT OSMESA_FOUND AND NOT EGL_FOUND)
  message(FATAL_ERROR "render: neither OSMesa (libosmesa6-dev) nor EGL (libegl-dev) was found")
endif()

add_library(ovoid_render STATIC
  context.cpp
  gl_functions.cpp
  scene.cpp
  camera.cpp
  tessellation.cpp
  view.cpp
  renderer.cpp
  image.cpp
  shared_library.cpp
  stock_scenes.cpp
  text.cpp
)
add_library(ovoid::render ALIAS ovoid_render)
target_include_directories(ovoid_render PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           PRIVATE ${OVOID_GLCOREARB_DIR})
target_link_libraries(ovoid_render PUBLIC ovoid_core PRIVATE PkgConfig::STB ovoid_warnings
                                                            ${CMAKE_DL_LIBS})
target_compile_definitions(ovoid_render PRIVATE OVOID_OSMESA_LIBRARY="${OVOID_OSMESA_LIBRARY}"
                                                OVOID_EGL_LIBRARY="${OVOID_EGL_LIBRARY}")
if(OSMESA_FOUND)
  target_sources(ovoid_render PRIVATE context_osmesa.cpp)
  target_compile_definitions(ovoid_render PRIVATE OVOID_RENDER_HAVE_OSMESA)
  target_include_directories(ovoid_render PRIVATE ${OSMESA_INCLUDE_DIRS})
endif()
if(EGL_FOUND)
  target_sources(ovoid_render PRIVATE context_egl.cpp)
  target_compile_definitions(ovoid_render PRIVATE OVOID_RENDER_HAVE_EGL)
  target_include_directories(ovoid_render PRIVATE ${EGL_INCLUDE_DIRS})
endif()
# Text on images (render/text.h): DejaVu Sans from Debian's fonts-dejavu-core, found here; a
# missing font is a clear error at run time only when text is drawn ($OVOID_FONT overrides).
find_file(OVOID_FONT_FILE DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu
          /usr/share/fonts/TTF /usr/share/fonts/dejavu NO_DEFAULT_PATH)
if(NOT OVOID_FONT_FILE)
  message(WARNING "render: DejaVuSans.ttf not found (Debian: fonts-dejavu-core); labels will fail")
  set(OVOID_FONT_FILE "")
endif()
set_property(SOURCE text.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             OVOID_FONT_FILE="${OVOID_FONT_FILE}")
message(STATUS "render: OSMesa ${OSMESA_FOUND}, EGL ${EGL_FOUND}")
