# The app's logic, without a window.
skein_add_test(test_app SOURCES test_input_controller.cpp test_document_controller.cpp
  test_document_worker.cpp
  test_paper_mode.cpp test_axis_widget_view.cpp test_patch_command.cpp test_pen_track.cpp
  LIBS skein_app LABELS app)
skein_add_test(test_input_script SOURCES test_input_script.cpp LIBS skein_app LABELS app)
# The real app in a window: each run on an Xvfb server of its own (support/xvfb.h), so these run
# in parallel with each other and with the rest. Label app_display: ctest -L and -LE take
# regular expressions, so -L app selects them with the app's logic, -LE display leaves them out.
# Their windows have no multisampling (SKEIN_GL_SAMPLES=0, app/app.cpp): Mesa's llvmpipe draws
# the 4 samples a user's window has at about three times the CPU, and no test looks at them.
skein_add_test(test_app_window SOURCES test_app_window.cpp test_app_methods3d.cpp
  test_app_shell.cpp test_app_loop.cpp test_app_skip.cpp LIBS skein_app LABELS app_display EXE
  ENVIRONMENT SKEIN_GL_SAMPLES=0)
# The real app drawn on through the window system (XTest), its frames slowed on purpose.
skein_add_test(test_app_pointer SOURCES test_app_pointer.cpp LIBS X11::X11 X11::Xtst
  LABELS app_display EXE ENVIRONMENT SKEIN_GL_SAMPLES=0)
# The real app killed at random points of a scripted session (about 25 s): ctest -R AppCrash.
skein_add_test(test_app_crash SOURCES test_app_crash.cpp LIBS skein_app LABELS app_display EXE
  ENVIRONMENT SKEIN_GL_SAMPLES=0)
