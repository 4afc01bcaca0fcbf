# mesen_director: the shots, the automatic director and its cut list (CSV, CMX 3600 EDL): pure,
# the seeded random source only, so the show file and the director's tests need nothing else.
add_library(mesen_director
  cut_list.cpp
  director.cpp
  shot.cpp
)
target_include_directories(mesen_director PUBLIC include)
target_link_libraries(mesen_director PUBLIC mesen_random PRIVATE mesen_warnings)

# mesen_broadcast: the broadcast's cameras. The camera presets (the set's glTF camera nodes as
# named shots), the camera rigs of a show of N seats and their framing. Links mesen_show and
# mesen_render, the layers below it; no I/O of its own.
add_library(mesen_broadcast
  camera_presets.cpp
  camera_rigs.cpp
)
target_include_directories(mesen_broadcast PUBLIC include)
target_link_libraries(mesen_broadcast PUBLIC mesen_director mesen_show mesen_render PRIVATE mesen_warnings)

# mesen_recording: the program to MP4 (H.264 by libx264 and AAC, through FFmpeg's libraries).
# Apart from mesen_broadcast so the director's tests and users need no FFmpeg.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libavutil libswscale)
add_library(mesen_recording mp4_recorder.cpp)
target_include_directories(mesen_recording PUBLIC include)
target_link_libraries(mesen_recording PRIVATE PkgConfig::FFMPEG Threads::Threads mesen_warnings)
