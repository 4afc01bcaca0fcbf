# mesen_ui: the windows the studio shows pictures in (PresentWindow: GLFW, a swapchain on the
# studio's device): the operator console (Dear ImGui's panels over the blitted pictures) and the
# clean program window. Links mesen_render for the device and the targets it shows.
add_library(mesen_ui console.cpp console_panels.cpp present_window.cpp)
target_include_directories(mesen_ui PUBLIC include)
target_link_libraries(mesen_ui PUBLIC mesen_render PRIVATE mesen_imgui_backends mesen_warnings)
