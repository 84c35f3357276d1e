# dusk_io: EXR (OpenEXR), Draco, glTF 2.0 and every other image format (through the OIIO plugin).
dusk_module(io
  SOURCES draco_io.cpp exr_io.cpp gltf.cpp heightmap.cpp image_io.cpp
  PUBLIC dusk_foundation
  PRIVATE OpenEXR::OpenEXR draco::draco ${CMAKE_DL_LIBS})
target_compile_definitions(dusk_io PRIVATE DUSK_BUILD_PLUGIN_DIR="${CMAKE_BINARY_DIR}/lib")

# libdusk_oiio.so: every non-EXR image format through OpenImageIO, loaded with dlopen only when
# needed (see dusk/io/oiio_plugin.h). It sits next to the dusk executable in the build tree.
add_library(dusk_oiio MODULE oiio_plugin.cpp)
target_include_directories(dusk_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include $<TARGET_PROPERTY:dusk_foundation,INTERFACE_INCLUDE_DIRECTORIES>)
find_package(PNG REQUIRED)  # png_longjmp for the quiet libpng handlers (oiio_plugin.cpp)
target_link_libraries(dusk_oiio PRIVATE OpenImageIO::OpenImageIO PNG::PNG ${CMAKE_DL_LIBS} dusk_warnings)
set_target_properties(dusk_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_dependencies(dusk_io dusk_oiio)
