# Tables, JSON and glTF (src/report/) on procedural parts.
demold_add_test(test_report
  SOURCES test_report.cpp test_gltf.cpp
  LIBS demold_report demold_test_support nlohmann_json::nlohmann_json
       TinyGLTF::TinyGLTF)

# Pictures, glTF and the HTML report end to end (a headless Chromium check
# runs when /usr/bin/chromium is installed).
demold_add_test(test_visual_cli CLI TIMEOUT 300
  SOURCES test_visual_cli.cpp
  LIBS nlohmann_json::nlohmann_json)
