sare_add_qtest(tst_mainwindow SOURCES tst_mainwindow.cpp LIBS sare_ui LABEL ui)
sare_add_qtest(tst_studioscreenshot SOURCES tst_studioscreenshot.cpp LIBS Qt6::Gui LABEL ui)
target_compile_definitions(tst_studioscreenshot PRIVATE SARE_STUDIO_PATH="$<TARGET_FILE:sare-studio>")
add_dependencies(tst_studioscreenshot sare-studio)
