mesen_test(gazesim_unit_tests unit
  seat_recorder_test.cpp
  report_test.cpp
  trace_csv_test.cpp
)

mesen_test(cli_unit_tests unit
  cli_test.cpp
  progress_test.cpp
)
target_link_libraries(cli_unit_tests PRIVATE mesen_cli)
target_link_libraries(gazesim_unit_tests PRIVATE mesen_gazesim)

mesen_test(gazesim_stats_tests stats
  conversation_stats_test.cpp
  many_seats_test.cpp
  natural_figures_test.cpp
)
target_link_libraries(gazesim_stats_tests PRIVATE mesen_gazesim)

# The executable as a user runs it: exit status (OK or FAILS) and, optionally, a regular
# expression that stdout+stderr must match.
set(MESEN $<TARGET_FILE:mesen>)
function(mesen_cli_test name expect)
  cmake_parse_arguments(T "" "MATCH" "" ${ARGN})
  list(JOIN T_UNPARSED_ARGUMENTS "|" command)  # run_cli.cmake splits it again
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DEXPECT=${expect} "-DMATCH=${T_MATCH}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# Worked values of GAZE_MODEL.md §1 (α = β = 1).
mesen_cli_test(gaze_split_20 OK ${MESEN} gaze-split --yaw 20 MATCH "^Ex=13.3333 Hx=6.66667 Ey=0 Hy=0\n$")
mesen_cli_test(gaze_split_90 OK ${MESEN} gaze-split --alpha 1 --beta 1 --yaw -90 --pitch 15
               MATCH "^Ex=0 Hx=-67.5 Ey=7.5 Hy=7.5\n$")
mesen_cli_test(gaze_split_bad_alpha FAILS ${MESEN} gaze-split --alpha 2 --yaw 10 MATCH "--alpha")
mesen_cli_test(gaze_split_needs_yaw FAILS ${MESEN} gaze-split MATCH "--yaw is required")
mesen_cli_test(help OK ${MESEN} --help MATCH "gaze-sim")
mesen_cli_test(gaze_sim_help OK ${MESEN} gaze-sim --help MATCH "--hold")
# The command line a newcomer meets first (src/app/cli): help without a command, a mistyped
# command named with the nearest, numbers that are not numbers, and the exit codes.
mesen_cli_test(no_subcommand_prints_help OK ${MESEN} MATCH "Usage: mesen.*gaze-sim.*Exit codes: 0 done")
mesen_cli_test(help_command OK ${MESEN} help gaze-split MATCH "--yaw")
mesen_cli_test(help_alone OK ${MESEN} help MATCH "Usage: mesen")
mesen_cli_test(help_unknown EXIT2 ${MESEN} help gaze-simm MATCH "unknown command 'gaze-simm'; did you mean gaze-sim\\?")
mesen_cli_test(unknown_command EXIT2 ${MESEN} gaze-simm
               MATCH "unknown command 'gaze-simm'; did you mean gaze-sim\\?\ncommands: gaze-split, gaze-sim,")
mesen_cli_test(unknown_command_case EXIT2 ${MESEN} Render MATCH "did you mean render\\?")
mesen_cli_test(unknown_command_far EXIT2 ${MESEN} banana MATCH "unknown command 'banana'\ncommands:")
mesen_cli_test(gaze_split_nan EXIT2 ${MESEN} gaze-split --yaw nan MATCH "--yaw: 'nan' is not a finite number")
mesen_cli_test(gaze_split_inf EXIT2 ${MESEN} gaze-split --yaw 10 --pitch -inf MATCH "--pitch: '-inf' is not a finite number")
mesen_cli_test(gaze_split_not_a_number EXIT2 ${MESEN} gaze-split --yaw 20deg MATCH "--yaw: '20deg' is not a number")
mesen_cli_test(gaze_split_out_of_range EXIT2 ${MESEN} gaze-split --yaw 200 MATCH "--yaw: 200 is not in -180 … 180")
mesen_cli_test(gaze_sim_negative_seed EXIT2 ${MESEN} gaze-sim --seed -1 MATCH "--seed: '-1' is not a seed")
mesen_cli_test(gaze_sim_fractional_seats EXIT2 ${MESEN} gaze-sim --seats 2.5 MATCH "--seats: '2.5' is not a whole number")
# ./dev demo runs mesen demo with the user's options (tools/demo-command is what dev runs).
set(DEMO_COMMAND ${PROJECT_SOURCE_DIR}/tools/demo-command)
mesen_cli_test(dev_demo_user_options OK ${DEMO_COMMAND} --seconds 60 --out /tmp/o
               MATCH "^build/mesen\ndemo\n--seconds\n60\n--out\n/tmp/o\n$")
mesen_cli_test(dev_demo_defaults OK ${DEMO_COMMAND} MATCH "^build/mesen\ndemo\n$")
mesen_cli_test(gaze_sim_seats_with_rttm EXIT2 ${MESEN} gaze-sim --rttm ${CMAKE_CURRENT_SOURCE_DIR}/../data/short.rttm --seats 4
               MATCH "--seats cannot take effect with --rttm: the labels decide the seats")
mesen_cli_test(gaze_sim_minutes_with_rttm EXIT2 ${MESEN} gaze-sim --rttm ${CMAKE_CURRENT_SOURCE_DIR}/../data/short.rttm
               --minutes 3 MATCH "--minutes cannot take effect with --rttm")
mesen_cli_test(gaze_sim_plot_seconds_without_out EXIT2 ${MESEN} gaze-sim --minutes 0.1 --plot-seconds 10
               MATCH "--plot-seconds cannot take effect without --out")
mesen_cli_test(gaze_sim_trace_size_said_first OK ${MESEN} gaze-sim --minutes 0.5 --out ${CMAKE_CURRENT_BINARY_DIR}/gaze_sim_decimated
               --trace-every 9 MATCH "^gaze-sim: [^\n]*\n\ntrace: about [0-9.]+ MB a preset \\(2 seats, 300 frames, every 9th\\)\npreset ")
mesen_cli_test(gaze_sim_trace_every_without_out EXIT2 ${MESEN} gaze-sim --minutes 0.1 --trace-every 3
               MATCH "--trace-every cannot take effect without --out")
mesen_cli_test(gaze_sim_help_examples OK ${MESEN} gaze-sim --help MATCH "Examples:\n  mesen gaze-sim")
# Outputs are checked before any work (cli/outputs.hpp).
mesen_cli_test(render_out_is_a_folder EXIT2 ${MESEN} render --out ${CMAKE_CURRENT_BINARY_DIR} MATCH "is a folder")
# /proc takes no files, for root too: refused before the device starts, not at the end.
mesen_cli_test(render_out_unwritable EXIT2 ${MESEN} render --out /proc/mesen_x.png MATCH "folder '/proc' is not writable")
mesen_cli_test(render_out_under_a_file EXIT2 ${MESEN} render --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt/x.png
               MATCH "CMakeLists.txt' is not a folder")
mesen_cli_test(vad_out_folder_missing EXIT2 ${MESEN} vad --audio ${PROJECT_SOURCE_DIR}/assets/conversation/two_mics.flac
               --out /nonexistent/labels.rttm MATCH "--out '/nonexistent/labels.rttm': folder '/nonexistent' does not exist")
mesen_cli_test(vad_out_wrong_extension EXIT2 ${MESEN} vad --audio ${PROJECT_SOURCE_DIR}/assets/conversation/two_mics.flac
               --out labels.txt MATCH "name it \\*.rttm")
mesen_cli_test(make_conversation_labels_folder_missing EXIT2 ${MESEN} make-conversation --out-audio /tmp/mesen_cli_a.flac
               --out-labels /nonexistent/a.rttm MATCH "--out-labels '/nonexistent/a.rttm': folder '/nonexistent' does not exist")
mesen_cli_test(gaze_sim_out_is_a_file EXIT2 ${MESEN} gaze-sim --minutes 0.1 --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt
               MATCH "a file of that name is in the way of the folder")
# Files that are not what they are given as are named for what they are.
mesen_cli_test(avatar_info_of_a_png EXIT2 ${MESEN} avatar-info ${PROJECT_SOURCE_DIR}/docs/images/render_wide.png
               MATCH "is a PNG image, not a glTF or VRM file")
mesen_cli_test(avatar_info_of_the_set OK ${MESEN} avatar-info ${PROJECT_SOURCE_DIR}/assets/set/studio.glb
               MATCH "NOT AN AVATAR: this is a set")
mesen_cli_test(render_with_the_set_as_avatar EXIT2 ${MESEN} render --avatar ${PROJECT_SOURCE_DIR}/assets/set/studio.glb
               --out /tmp/mesen_cli_set.png MATCH "--avatar '.*studio.glb': this is a set")
mesen_cli_test(vad_eval_labels_of_another_recording OK ${MESEN} vad-eval
               --audio ${PROJECT_SOURCE_DIR}/assets/conversation/two_mics.flac
               --labels ${CMAKE_CURRENT_SOURCE_DIR}/../data/other_recording.rttm
               MATCH "is for 'interview', not 'two_mics'.*run to 130.5 s, past the end of .*two_mics.flac' \\(120.0 s\\)")
mesen_cli_test(missing_avatar_is_bad_input EXIT2 ${MESEN} render --avatar /nonexistent.vrm --out /tmp/mesen_cli_x.png
               MATCH "avatar file '/nonexistent.vrm'")
mesen_cli_test(gaze_sim_missing_rttm FAILS ${MESEN} gaze-sim --rttm /nonexistent.rttm MATCH "nonexistent.rttm")
mesen_cli_test(gaze_sim_bad_preset FAILS ${MESEN} gaze-sim --preset nope MATCH "--preset 'nope': unknown")
mesen_cli_test(gaze_sim_bad_rttm FAILS ${MESEN} gaze-sim --rttm ${CMAKE_CURRENT_SOURCE_DIR}/../data/bad_fields.rttm
               MATCH "labels file '.*bad_fields.rttm', line 3: start 'x1.5'")
mesen_cli_test(gaze_sim_rttm OK ${MESEN} gaze-sim --preset paper --rttm ${CMAKE_CURRENT_SOURCE_DIR}/../data/short.rttm
               MATCH "paper +listening")
mesen_cli_test(gaze_sim_json OK ${MESEN} gaze-sim --minutes 2 --json
               MATCH "^{\n  \"rows\": \\[\n    {\"preset\": \"paper\", \"state\": \"speech-start\", \"R\": 0.75, \"L_ms\": 1500, \"share_at_partner\": .*\"human_figures\": \\[\n    {\"preset\": \"paper\", \"figure\": \"listener looks at speaker\"")
# A one-minute hold is judged with the tolerance a minute implies: every row of both presets ok.
string(REPEAT "[^\n]*share ok, look ok\n" 11 every_row_ok)
mesen_cli_test(gaze_sim_short_hold_is_judged_fairly OK ${MESEN} gaze-sim --hold --minutes 1 MATCH "${every_row_ok}")
mesen_cli_test(gaze_sim_natural_figures OK ${MESEN} gaze-sim --minutes 3 --preset natural
               MATCH "speaker looks at listener")

# --out writes a trace and a plot that a script can read back.
add_test(NAME cli.gaze_sim_out
         COMMAND ${CMAKE_COMMAND} -DMESEN=${MESEN} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gaze_sim_out
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gaze_sim_out.cmake)
set_tests_properties(cli.gaze_sim_out PROPERTIES LABELS cli)

# vad and vad-eval on bad input: a clear message naming the file, never a crash.
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/../data)
mesen_cli_test(vad_mono FAILS ${MESEN} vad --audio ${DATA}/mono.wav MATCH "mono.wav': 1 channel.*one channel per seat")
mesen_cli_test(vad_empty FAILS ${MESEN} vad --audio ${DATA}/empty.wav MATCH "empty.wav': (it holds no samples|cannot read)")
mesen_cli_test(vad_nan FAILS ${MESEN} vad --audio ${DATA}/nan.wav MATCH "nan.wav': sample 1234 of channel 1 is not a number")
mesen_cli_test(vad_truncated EXIT2 ${MESEN} vad --audio ${DATA}/truncated.flac MATCH "truncated.flac': a FLAC file, but truncated or damaged")
mesen_cli_test(vad_missing FAILS ${MESEN} vad --audio /nonexistent.flac MATCH "nonexistent.flac")
mesen_cli_test(vad_eval_needs_labels FAILS ${MESEN} vad-eval --audio ${DATA}/nan.wav MATCH "--labels is required")
mesen_cli_test(vad_help OK ${MESEN} vad --help MATCH "--audio")

# audio-devices lists what PortAudio sees; with no sound card (CI) that is nothing, and it says so.
mesen_cli_test(audio_devices OK ${MESEN} audio-devices
               MATCH "(index +channels +default rate +host API +name\n|No audio input devices found)")
# With a file-fed ALSA device (no hardware needed) it lists that device, its rate and host API.
mesen_cli_test(audio_devices_virtual OK ${MESEN} audio-devices MATCH "\n +[0-9]+ +[0-9]+ +48000 Hz +ALSA +mesen_cli_mic\n")
set_tests_properties(cli.audio_devices_virtual PROPERTIES ENVIRONMENT
  "ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:${CMAKE_CURRENT_SOURCE_DIR}/../data/capture.asoundrc;HOME=${CMAKE_CURRENT_BINARY_DIR}")

# make-conversation: arguments checked before any speech is made; a short run prints its summary.
mesen_cli_test(make_conversation_bad_crosstalk FAILS ${MESEN} make-conversation --out-audio x.flac --out-labels x.rttm
               --crosstalk-db 5 MATCH "--crosstalk-db: 5 is not in -30 … -6")
mesen_cli_test(make_conversation_needs_labels FAILS ${MESEN} make-conversation --out-audio x.flac
               MATCH "--out-labels is required")
mesen_cli_test(make_conversation_bad_format FAILS ${MESEN} make-conversation --out-audio x.mp3 --out-labels x.rttm
               MATCH "--out-audio 'x.mp3': name it \\*.flac or \\*.wav")
mesen_cli_test(make_conversation_bad_voices FAILS ${MESEN} make-conversation --out-audio x.flac --out-labels x.rttm
               --voices en-us MATCH "--voices 'en-us': give 2 espeak-ng voices, one per seat")
mesen_cli_test(make_conversation_unknown_voice FAILS ${MESEN} make-conversation --minutes 0.05
               --out-audio ${CMAKE_CURRENT_BINARY_DIR}/mc_bad.flac --out-labels ${CMAKE_CURRENT_BINARY_DIR}/mc_bad.rttm
               --voices en-us,xx-nope MATCH "espeak-ng voice 'xx-nope'")
mesen_cli_test(make_conversation_short OK ${MESEN} make-conversation --minutes 0.1 --seed 3 --snr-db 25
               --out-audio ${CMAKE_CURRENT_BINARY_DIR}/mc.wav --out-labels ${CMAKE_CURRENT_BINARY_DIR}/mc.rttm
               MATCH "^6.0 s of conversation .*crosstalk -12.0 dB .*SNR 25.0 dB")

# avatar-info: the test avatars (written by tests/avatar's write_test_avatars), assimp-testmodels'
# samples and broken files (Debian package), and bad input: one clear line naming the file.
set(AVATARS ${MESEN_TEST_AVATAR_DIR})
set(GLTF2 /usr/share/assimp/models/glTF2)
mesen_cli_test(avatar_info_help OK ${MESEN} avatar-info --help MATCH "--bone-map")
mesen_cli_test(avatar_info_vrm1 OK ${MESEN} avatar-info ${AVATARS}/test_vrm1.vrm
               MATCH "VRM 1.0 \\(spec 1.0\\), 'Test' by mesen\n.*humanoid \\(VRM 1.0 humanoid\\): 17 of 55 bones, eyes: yes\n.*  happy +preset, morph binds 0, colour binds 1.*overrides blink=block.*lookAt: bone, offset from head \\(0.000, 0.060, 0.050\\) m. horizontal inner 90°→8°")
mesen_cli_test(avatar_info_vrm0 OK ${MESEN} avatar-info ${AVATARS}/test_vrm0.vrm
               MATCH "VRM 0.x .*turned 180° about \\+Y to face \\+Z.*  aa +preset, morph binds 2.*lookAt: expression")
mesen_cli_test(avatar_info_plain OK ${MESEN} avatar-info ${AVATARS}/test_plain.glb
               MATCH "humanoid \\(bone names\\): 17 of 55 bones.*  leftLowerArm +node 13 'LeftLowerArm'")
mesen_cli_test(avatar_info_bone_map OK ${MESEN} avatar-info ${AVATARS}/test_plain.glb --bone-map ${DATA}/bone_map.txt
               MATCH "humanoid \\(mapping file\\): 3 of 55 bones.*leftUpperLeg +MISSING \\(required\\)")
mesen_cli_test(avatar_info_bad_bone_map FAILS ${MESEN} avatar-info ${AVATARS}/test_plain.glb --bone-map ${DATA}/bad_bone_map.txt
               MATCH "^mesen: bone map '.*bad_bone_map.txt', line 2: expected 'bone = node name'\n$")
mesen_cli_test(avatar_info_missing FAILS ${MESEN} avatar-info /nonexistent.vrm
               MATCH "^mesen: avatar file '/nonexistent.vrm': cannot open it")
mesen_cli_test(avatar_info_not_gltf FAILS ${MESEN} avatar-info ${DATA}/short.rttm MATCH "avatar file '.*short.rttm': ")
if(EXISTS ${GLTF2})
  mesen_cli_test(avatar_info_skin OK ${MESEN} avatar-info ${GLTF2}/simple_skin/simple_skin.gltf
                 MATCH "1 skins \\(2 joints")
  mesen_cli_test(avatar_info_textured OK ${MESEN} avatar-info ${GLTF2}/BoxTextured-glTF-Binary/BoxTextured.glb
                 MATCH "1 images \\(1 decoded\\).*lookAt: none \\(no eyes")
  mesen_cli_test(avatar_info_bad_array FAILS ${MESEN} avatar-info ${GLTF2}/wrongTypes/badArray.gltf
                 MATCH "^mesen: avatar file '.*badArray.gltf': glTF JSON: meshes\\[0\\].primitives is an object, expected an array\n$")
  mesen_cli_test(avatar_info_index_out_of_range FAILS ${MESEN} avatar-info ${GLTF2}/IndexOutOfRange/IndexOutOfRange.gltf
                 MATCH "IndexOutOfRange.gltf': mesh 0 'Mesh' primitive 0 index 0 is 255, past its 24 vertices")
  mesen_cli_test(avatar_info_missing_bin FAILS ${MESEN} avatar-info ${GLTF2}/MissingBin/BoxTextured.gltf
                 MATCH "BoxTextured.gltf': File not found : BoxTextured0.bin")
  mesen_cli_test(avatar_info_recursive FAILS ${MESEN} avatar-info ${GLTF2}/RecursiveNodes/RecursiveNodes.gltf
                 MATCH "RecursiveNodes.gltf': its nodes form a cycle")
endif()

# render and render-bench: every bad argument gives one line naming it, before any GPU work.
set(OUTDIR ${CMAKE_CURRENT_BINARY_DIR})
mesen_cli_test(render_help OK ${MESEN} render --help MATCH "--time.*--conversation.*--seed.*--look-yaw.*--time T plays the conversation.*is replaced")
mesen_cli_test(render_needs_out FAILS ${MESEN} render MATCH "--out is required")
mesen_cli_test(render_bad_size FAILS ${MESEN} render --size 1280by720 --out ${OUTDIR}/x.png
               MATCH "^mesen: --size '1280by720': expected WIDTHxHEIGHT in pixels, as in 1280x720\n$")
mesen_cli_test(render_zero_size FAILS ${MESEN} render --size 0x720 --out ${OUTDIR}/x.png
               MATCH "--size '0x720': the width must be 1…8192 px")
mesen_cli_test(render_huge_size FAILS ${MESEN} render --size 1280x9000 --out ${OUTDIR}/x.png
               MATCH "--size '1280x9000': the height must be 1…8192 px")
mesen_cli_test(render_bad_weight FAILS ${MESEN} render --expression aa=1.5 --out ${OUTDIR}/x.png
               MATCH "--expression 'aa=1.5': weight 1.5 of aa is outside 0…1")
mesen_cli_test(render_weight_not_number FAILS ${MESEN} render --expression blink=lots --out ${OUTDIR}/x.png
               MATCH "--expression 'blink=lots': weight 'lots' of blink is not a number")
mesen_cli_test(render_expression_no_weight FAILS ${MESEN} render --expression aa,blink=1 --out ${OUTDIR}/x.png
               MATCH "--expression 'aa,blink=1': 'aa' is not name=weight")
mesen_cli_test(render_expression_twice FAILS ${MESEN} render --expression aa=1,aa=0 --out ${OUTDIR}/x.png
               MATCH "aa is given twice")
mesen_cli_test(render_unknown_expression FAILS ${MESEN} render --expression aa=1,wink=1 --out ${OUTDIR}/x.png
               MATCH "--expression 'wink': avatar '.*host.vrm' has no such expression \\(it has: .*aa .*blink")
mesen_cli_test(render_unknown_camera FAILS ${MESEN} render --camera crane --out ${OUTDIR}/x.png
               MATCH "camera 'crane': the set has no such camera \\(it has: wide, twoshot, closeup-a, closeup-b\\)")
mesen_cli_test(render_bad_look FAILS ${MESEN} render --look-yaw 120 --out ${OUTDIR}/x.png MATCH "--look-yaw: 120 is not in -90 … 90")
mesen_cli_test(render_bad_time FAILS ${MESEN} render --time -1 --out ${OUTDIR}/x.png MATCH "--time")
mesen_cli_test(render_time_past_the_conversation FAILS ${MESEN} render --time 500 --out ${OUTDIR}/x.png
  MATCH "--time 500.00: conversation audio '[^']*two_mics.flac' is 120.00 s long")
mesen_cli_test(render_conversation_missing FAILS ${MESEN} render --time 1 --conversation /nonexistent/talk.flac --out ${OUTDIR}/x.png
  MATCH "/nonexistent/talk.flac")
mesen_cli_test(render_out_folder_missing FAILS ${MESEN} render --out /nonexistent/dir/x.png
               MATCH "--out '/nonexistent/dir/x.png': folder '/nonexistent/dir' does not exist")
mesen_cli_test(render_out_not_png FAILS ${MESEN} render --out ${OUTDIR}/x.jpg MATCH "x.jpg': name it \\*.png")
mesen_cli_test(render_missing_avatar FAILS ${MESEN} render --avatar /nonexistent.vrm --out ${OUTDIR}/x.png
               MATCH "avatar file '/nonexistent.vrm': cannot open it")
mesen_cli_test(render_three_avatars FAILS ${MESEN} render --avatar a.vrm --avatar b.vrm --avatar c.vrm --out ${OUTDIR}/x.png
               MATCH "--avatar given 3 times: the set .* has 2 seats")
# A glTF file without seat anchors (the test avatar) as the set.
mesen_cli_test(render_set_without_seats FAILS ${MESEN} render --set ${AVATARS}/test_plain.glb --out ${OUTDIR}/x.png
               MATCH "set file '.*test_plain.glb': no node 'seat_a'")
mesen_cli_test(render_bench_help OK ${MESEN} render-bench --help MATCH "--stereo.*--frames.*multiview")
mesen_cli_test(render_bench_bad_size FAILS ${MESEN} render-bench --size 12x MATCH "--size '12x': expected WIDTHxHEIGHT")

# Rendering on lavapipe (label render): a PNG of the asked size; the picture's content is
# checked against the set's anchors in tests/show.
add_test(NAME cli.render_default
         COMMAND ${CMAKE_COMMAND} -DMESEN=${MESEN} "-DRENDER_ARGS=--software|--size|200x120|--camera|twoshot"
                 -DOUT=${OUTDIR}/render_default.png -DWIDTH=200 -DHEIGHT=120 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_png.cmake)
add_test(NAME cli.render_one_avatar_expressions
         COMMAND ${CMAKE_COMMAND} -DMESEN=${MESEN}
                 "-DRENDER_ARGS=--software|--size|96x64|--camera|closeup-a|--avatar|${PROJECT_SOURCE_DIR}/assets/avatars/guest.vrm|--expression|aa=0.8,blink=1|--look-yaw|20|--time|1.5"
                 -DOUT=${OUTDIR}/render_one.png -DWIDTH=96 -DHEIGHT=64 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_png.cmake)
add_test(NAME cli.render_quality_full
         COMMAND ${CMAKE_COMMAND} -DMESEN=${MESEN} "-DRENDER_ARGS=--software|--size|64x36|--quality|full"
                 -DOUT=${OUTDIR}/render_full.png -DWIDTH=64 -DHEIGHT=36 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_png.cmake)
set_tests_properties(cli.render_default cli.render_one_avatar_expressions cli.render_quality_full PROPERTIES LABELS "cli;render")
# On lavapipe without --quality: fast, said in one line; with it, what was asked.
set_tests_properties(cli.render_default PROPERTIES PASS_REGULAR_EXPRESSION "ok: .*quality fast, the default on a software device.*quality fast\\)")
set_tests_properties(cli.render_quality_full PROPERTIES PASS_REGULAR_EXPRESSION "ok: .*quality full\\) on llvmpipe")
mesen_cli_test(render_bad_quality FAILS ${MESEN} render --quality best --out ${OUTDIR}/x.png MATCH "--quality 'best': expected full or fast")
mesen_cli_test(render_bench_small OK ${MESEN} render-bench --software --size 64x36 --frames 2
               MATCH "render-bench on llvmpipe.*\n64x36 +full +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+.*\n64x36 +fast +[0-9.]+")
mesen_cli_test(render_seed_without_time EXIT2 ${MESEN} render --seed 3 --out /tmp/mesen_cli_seed.png
               MATCH "--seed cannot take effect without --time")
# render --time says who speaks then and where each avatar looks.
mesen_cli_test(render_time_says_who_speaks OK ${MESEN} render --software --time 5 --camera closeup-a --size 48x32
               --out ${CMAKE_CURRENT_BINARY_DIR}/render_time_says.png
               MATCH "at 5.00 s:\n  seat a speaking \\(speaking<5s\\), looking [^\n]*\n  seat b not speaking \\(listening\\), looking ")
set_tests_properties(cli.render_time_says_who_speaks PROPERTIES LABELS "cli;render")
# --size with --stereo is one stereo case of that size per eye, nothing else; --size with --show cannot take effect.
mesen_cli_test(render_bench_stereo_of_a_size OK ${MESEN} render-bench --software --size 64x36 --stereo --frames 1
               --quality fast MATCH "\nstereo 2x64x36 +fast[^\n]*\n$")
mesen_cli_test(render_bench_size_with_show EXIT2 ${MESEN} render-bench --size 64x36 --show
               MATCH "--size cannot take effect with --show")
set_tests_properties(cli.render_bench_stereo_of_a_size PROPERTIES LABELS "cli;render")
# --json: one object per case and quality, the GPU's passes timed.
mesen_cli_test(render_bench_json OK ${MESEN} render-bench --software --size 64x36 --frames 1 --quality fast --json
               MATCH "^\\[\n  {\"view\": \"64x36\", \"width\": 64, \"height\": 36, \"layers\": 1, \"quality\": \"fast\", \"fps\": [0-9.]+, .*\"gpu_ms\": {\"skinning\": [0-9.]+, \"shadow\": [0-9.]+, \"colour\": [0-9.]+.*}\n\\]")
mesen_cli_test(render_bench_bad_quality FAILS ${MESEN} render-bench --quality best MATCH "--quality 'best': expected full or fast")
set_tests_properties(cli.render_bench_small cli.render_bench_json PROPERTIES LABELS "cli;render")

# Every command line of the README's fenced blocks runs (shortened), and prints what the README
# shows of it: the README cannot drift from the program.
add_test(NAME cli.readme_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.sh README.md $<TARGET_FILE_DIR:mesen>
                 ${CMAKE_CURRENT_BINARY_DIR}/readme_scratch
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.readme_commands PROPERTIES LABELS "cli;render" TIMEOUT 900)

add_test(NAME cli.interrupt_leaves_no_partial_trace
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_leaves_no_partial.sh $<TARGET_FILE:mesen>
                 ${CMAKE_CURRENT_BINARY_DIR}/interrupted_gaze_sim)
set_tests_properties(cli.interrupt_leaves_no_partial_trace PROPERTIES LABELS cli TIMEOUT 120)

# `mesen participant` on the simulated headset through the stock loader (label client): the
# performer's view captured and checked against where the poses put things.
find_package(PNG REQUIRED)
add_executable(participant_client_tests participant_view_test.cpp participant_faults_test.cpp studio_test.cpp
               studio_faults_test.cpp participant_run.cpp)
target_link_libraries(participant_client_tests PRIVATE GTest::gtest_main mesen_showrender mesen_demo fmt::fmt PNG::PNG mesen_warnings)
target_compile_definitions(participant_client_tests PRIVATE "MESEN_EXE=\"$<TARGET_FILE:mesen>\""
                                                            "MESEN_SIMXR_MANIFEST=\"${MESEN_SIMXR_MANIFEST}\""
                                                            "MESEN_ASSET_DIR=\"${PROJECT_SOURCE_DIR}/assets\""
                                                            "MESEN_TEST_DATA_DIR=\"${PROJECT_SOURCE_DIR}/tests/data\"")
add_dependencies(participant_client_tests mesen mesen_simxr)
gtest_discover_tests(participant_client_tests PROPERTIES LABELS client TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# mesen participant's arguments and its live mic, on the simulated headset (tiny eyes, 20 frames).
mesen_cli_test(participant_needs_solo EXIT2 ${MESEN} participant MATCH "or --solo to run alone")
mesen_cli_test(participant_bad_head EXIT2 ${MESEN} participant --solo --head sideways MATCH "--head 'sideways': expected model, hmd or blend")
mesen_cli_test(participant_bad_seat EXIT2 ${MESEN} participant --solo --seat c MATCH "--seat 'c': expected a letter from a to b \\(--seats 2\\)")
mesen_cli_test(participant_mic_channel_alone EXIT2 ${MESEN} participant --solo --mic-channel 1 MATCH "--mic-channel cannot take effect without --mic or --mic-file")
mesen_cli_test(participant_live_mic OK ${MESEN} participant --solo --frames 20 --resolution-scale 0.1 --mic mesen_cli_mic
               MATCH "mic: seat a from 'mesen_cli_mic' at 48000 Hz.*frames: 19 drawn of 20")
mesen_cli_test(participant_missing_mic OK ${MESEN} participant --solo --frames 20 --resolution-scale 0.1 --mic no_such_mic
               MATCH "mic: seat a silent \\(no device\\): .*no_such_mic.*frames: 19 drawn of 20")
mesen_cli_test(participant_two_mics EXIT2 ${MESEN} participant --solo --mic mesen_cli_mic --mic-file x.flac
               MATCH "--mic and --mic-file: one mic or the other")
mesen_cli_test(participant_mic_file_missing EXIT2 ${MESEN} participant --solo --mic-file /no/such.flac
               MATCH "audio file '/no/such.flac': cannot read it")
mesen_cli_test(participant_mic_file_channel EXIT2 ${MESEN} participant --solo --mic-file ${PROJECT_SOURCE_DIR}/assets/conversation/two_mics.flac
               --mic-channel 2 MATCH "2 channels. --mic-channel 2 is past them \\(from 0\\)")
# The show file: a mistake named by file, line and column, before anything starts.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_show.toml "name = \"x\"\nrate_hz = 1\n")
mesen_cli_test(studio_bad_show_file EXIT2 ${MESEN} studio --seconds 1 --show-file ${CMAKE_CURRENT_BINARY_DIR}/bad_show.toml
               MATCH "bad_show.toml:2:11: 'rate_hz' must be a number from 10 to 500")
mesen_cli_test(demo_bad_show_file EXIT2 ${MESEN} demo --show-file ${CMAKE_CURRENT_BINARY_DIR}/bad_show.toml
               MATCH "bad_show.toml:2:11: 'rate_hz' must be a number from 10 to 500")
# The program: a camera the show lacks, a recording that cannot be written, a frame rate past the show's.
mesen_cli_test(studio_bad_program_camera EXIT2 ${MESEN} studio --seconds 1 --program-camera crane --cut-list ${CMAKE_CURRENT_BINARY_DIR}/cuts.csv
               MATCH "--program-camera 'crane': no such camera \\(the show has: auto, wide, twoshot, audience, closeup-a, ots-a, closeup-b, ots-b, free\\)")
mesen_cli_test(studio_record_unwritable EXIT2 ${MESEN} studio --seconds 1 --record /nonexistent/show.mp4
               MATCH "--record: /nonexistent/show.mp4: cannot write the file")
mesen_cli_test(demo_seats_against_the_show_file EXIT2 ${MESEN} demo --seats 2 --show-file ${CMAKE_CURRENT_SOURCE_DIR}/../data/three_seats.toml
               MATCH "--seats 2: the show file '.*three_seats.toml' has 3 seats")
mesen_cli_test(demo_record_fps_past_the_headsets EXIT2 ${MESEN} demo --record-fps 60
               MATCH "--record-fps 60: more frames a second than --headset-rate 30")
# The console without a display: refused by name, before the show starts.
mesen_cli_test(studio_console_without_display EXIT2 env -u DISPLAY -u WAYLAND_DISPLAY ${MESEN} studio --seconds 1 --console
               MATCH "--console: no window: GLFW could not start \\(X11: The DISPLAY environment variable is missing\\)")
# The recording benchmark runs and prints its table (figures are not asserted: a benchmark).
mesen_cli_test(record_bench_runs OK ${MESEN} record-bench --software --frames 2 --size 64x36 --out-dir ${CMAKE_CURRENT_BINARY_DIR}
               MATCH "64x36 +fast +[0-9.]+ +[0-9.]+  llvmpipe")
# mesen studio on its own audio interface, live (the file-backed ALSA device: zeros, two channels).
mesen_cli_test(studio_live_mics OK ${MESEN} studio --listen 127.0.0.1:0 --seconds 1 --mics mesen_cli_mic
               MATCH "mic: seat a from 'mesen_cli_mic' channel 0 at 48000 Hz\n[^\n]*mic: seat b from 'mesen_cli_mic' channel 1 at 48000 Hz")
mesen_cli_test(studio_missing_mics OK ${MESEN} studio --listen 127.0.0.1:0 --seconds 1 --mics no_such_mic
               MATCH "mic: seat a silent \\(no device\\): [^\n]*no_such_mic[^\n]*tries again every 2 s.*studio: [0-9]+ ticks")
mesen_cli_test(studio_mics_not_virtual EXIT2 ${MESEN} studio --listen 127.0.0.1:0 --seconds 1 --mics x --virtual-clock
               MATCH "--mics: live mics run on the real clock")
set_tests_properties(cli.studio_live_mics cli.studio_missing_mics PROPERTIES ENVIRONMENT
  "ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:${CMAKE_CURRENT_SOURCE_DIR}/../data/capture.asoundrc")
set_tests_properties(cli.participant_live_mic cli.participant_missing_mic PROPERTIES ENVIRONMENT
  "XR_RUNTIME_JSON=${MESEN_SIMXR_MANIFEST};ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:${CMAKE_CURRENT_SOURCE_DIR}/../data/capture.asoundrc;HOME=${CMAKE_CURRENT_BINARY_DIR}")
mesen_cli_test(participant_vulkan_enable1 OK ${MESEN} participant --solo --frames 20 --resolution-scale 0.1 --xr-vulkan enable1 --validation
               MATCH "through XR_KHR_vulkan_enable,.*frames: 19 drawn of 20.*Vulkan validation: 0 messages")
mesen_cli_test(participant_eye_gaze OK ${MESEN} participant --solo --frames 20 --validation
               MATCH ", eye gaze\n.*frames: 19 drawn of 20.*Vulkan validation: 0 messages")
set_tests_properties(cli.participant_vulkan_enable1 PROPERTIES ENVIRONMENT "XR_RUNTIME_JSON=${MESEN_SIMXR_MANIFEST}")
set_tests_properties(cli.participant_eye_gaze PROPERTIES ENVIRONMENT
  "XR_RUNTIME_JSON=${MESEN_SIMXR_MANIFEST};MESEN_SIMXR_SCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/../data/participant_eye_gaze.toml")

# The studio's arguments: a secretless studio beyond loopback, bad addresses and secrets.
mesen_cli_test(studio_no_secret_beyond_loopback EXIT2 ${MESEN} studio --listen 0.0.0.0:7480 --seconds 1
               MATCH "a studio without a secret listens on this machine only")
mesen_cli_test(studio_bad_listen EXIT2 ${MESEN} studio --seconds 1 --listen 7480 MATCH "--listen '7480': expected HOST:PORT")
mesen_cli_test(studio_bad_port EXIT2 ${MESEN} studio --seconds 1 --listen 127.0.0.1:99999 MATCH "the port '99999' is not a number from 0 to 65535")
mesen_cli_test(studio_short_secret EXIT2 ${MESEN} studio --seconds 1 --secret-file ${CMAKE_CURRENT_SOURCE_DIR}/../data/short.secret
               MATCH "is 9 characters. use 16 or more")
mesen_cli_test(participant_solo_and_studio EXIT2 ${MESEN} participant --solo --studio 127.0.0.1:7480 MATCH "one or the other")

# mesen demo end to end (label e2e): studio and two participants, 20 s of show on the virtual clock.
add_executable(demo_e2e_tests demo_test.cpp participant_run.cpp)
target_link_libraries(demo_e2e_tests PRIVATE GTest::gmock GTest::gtest_main mesen_render mesen_speech mesen_broadcast mesen_mp4_probe fmt::fmt mesen_warnings)
target_compile_definitions(demo_e2e_tests PRIVATE "MESEN_EXE=\"$<TARGET_FILE:mesen>\"" "MESEN_SIMXR_MANIFEST=\"${MESEN_SIMXR_MANIFEST}\""
                                                  "MESEN_ASSET_DIR=\"${PROJECT_SOURCE_DIR}/assets\"")
add_dependencies(demo_e2e_tests mesen mesen_simxr)
gtest_discover_tests(demo_e2e_tests PROPERTIES LABELS e2e TIMEOUT 600 DISCOVERY_TIMEOUT 60)

# Another seat's head through a bad network, on a virtual clock (label unit).
mesen_test(remote_seat_tests unit remote_motion_test.cpp)
target_link_libraries(remote_seat_tests PRIVATE mesen_showlive)
target_compile_definitions(remote_seat_tests PRIVATE "MESEN_ASSET_DIR=\"${PROJECT_SOURCE_DIR}/assets\"")

# The installed tree (cmake --install) runs from another folder with its own assets and runtime.
add_test(NAME cli.installed_runs_from_another_folder
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_runs.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/installed)
set_tests_properties(cli.installed_runs_from_another_folder PROPERTIES LABELS cli TIMEOUT 300)

# The show file (label unit).
mesen_test(show_file_tests unit show_file_test.cpp)
target_link_libraries(show_file_tests PRIVATE mesen_show_file)
mesen_test(seat_audio_tests unit seat_audio_test.cpp)
target_link_libraries(seat_audio_tests PRIVATE mesen_studio)

# Seats whose mics are their participants' (label unit): frames through the codec into the feed.
mesen_test(remote_mics_tests unit remote_mics_test.cpp)
target_link_libraries(remote_mics_tests PRIVATE mesen_showlive mesen_avatar)
target_compile_definitions(remote_mics_tests PRIVATE "MESEN_ASSET_DIR=\"${PROJECT_SOURCE_DIR}/assets\"")

# Which files a show draws, as the studio tells its participants (label unit).
mesen_test(model_identity_tests unit model_identity_test.cpp)
target_link_libraries(model_identity_tests PRIVATE mesen_showlive)
