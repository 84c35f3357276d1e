# dusk_render: the headless GL renderer. OSMesa and EGL are loaded with dlopen when a context is
# made (render/gl/context.h), so nothing here adds to the start-up time of other commands.
add_library(dusk_render STATIC gl/context.cpp gl/framebuffer.cpp gl/mesh.cpp gl/shader.cpp gl/texture.cpp output/preview.cpp post/stack.cpp renderer.cpp terrain_lod.cpp scene/animation.cpp scene/grass.cpp sequence/samples.cpp scene/pass.cpp scene/render_scene.cpp scene/water.cpp sun.cpp)
file(GLOB_RECURSE dusk_shaders CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/shaders/*.glsl
     ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(dusk_shader_pairs)
foreach(s IN LISTS dusk_shaders)
  list(APPEND dusk_shader_pairs "${s}=${PROJECT_SOURCE_DIR}/shaders/${s}")
endforeach()
dusk_embed_files(TARGET dusk_render NAME embeddedShader FILES ${dusk_shader_pairs})
dusk_embed_files(TARGET dusk_render NAME embeddedOcio FILES config.ocio=${PROJECT_SOURCE_DIR}/configs/ocio/config.ocio)
target_include_directories(dusk_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(dusk_render PRIVATE ${osmesa_INCLUDE_DIRS} ${egl_INCLUDE_DIRS})
target_link_libraries(dusk_render PUBLIC dusk_bake PRIVATE OpenColorIO::OpenColorIO ${CMAKE_DL_LIBS} dusk_warnings)
