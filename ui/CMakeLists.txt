# shr_ui: draws what core computed (OpenGL 3.3 core, ImGui), in a GLFW window or headless
# through EGL.
include(EmbedShaders)
shr_embed_shaders(${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp
                  ${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.h)

add_library(shr_ui
  src/colormap.cpp
  src/commands.cpp
  src/compare.cpp
  src/correction_editor.cpp
  src/egl_context.cpp
  src/gl_helpers.cpp
  src/headless.cpp
  src/imgui_setup.cpp
  src/layers.cpp
  src/mesh_layer.cpp
  src/overlay_renderer.cpp
  src/panels.cpp
  src/review.cpp
  src/sample_source.cpp
  src/scene.cpp
  src/session.cpp
  src/studio.cpp
  src/view_request.cpp
  src/view_state.cpp
  src/window.cpp
  src/wireframe.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp
)
target_include_directories(shr_ui PUBLIC include PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(shr_ui PRIVATE -Wall -Wextra)
target_link_libraries(shr_ui
  PUBLIC shr_core
  PRIVATE shr_json nlohmann_json::nlohmann_json PkgConfig::IMGUI glfw OpenGL::OpenGL
          OpenGL::EGL Threads::Threads ${CMAKE_DL_LIBS})
