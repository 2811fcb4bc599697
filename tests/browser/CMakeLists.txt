# Browser tests: real headless Chromium (Debian's) driven by playwright-core
# against a real `gda serve`. Screenshots land in the build tree.
find_program(GDA_NODE node)
if(GDA_NODE AND EXISTS /usr/bin/chromium AND EXISTS ${PROJECT_SOURCE_DIR}/node_modules/playwright-core)
  add_test(NAME browser.page_loads
           COMMAND ${GDA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/page_loads_test.mjs $<TARGET_FILE:gda>
                   ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
  set_tests_properties(browser.page_loads PROPERTIES LABELS browser TIMEOUT 120)
  add_test(NAME browser.real_agent_hit
           COMMAND ${GDA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/real_agent_hit_test.mjs $<TARGET_FILE:gda>
                   ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
  set_tests_properties(browser.real_agent_hit PROPERTIES LABELS browser TIMEOUT 180)
  add_test(NAME browser.narrow_screen
           COMMAND ${GDA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/narrow_screen_test.mjs $<TARGET_FILE:gda>
                   ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
  set_tests_properties(browser.narrow_screen PROPERTIES LABELS browser TIMEOUT 240)
  add_test(NAME browser.room_short_list
           COMMAND ${GDA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/room_short_list_test.mjs $<TARGET_FILE:gda>
                   ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
  set_tests_properties(browser.room_short_list PROPERTIES LABELS browser TIMEOUT 120)
  add_test(NAME browser.report
           COMMAND ${GDA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.mjs $<TARGET_FILE:gda>
                   ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
  set_tests_properties(browser.report PROPERTIES LABELS browser TIMEOUT 120)
  if(TARGET gda_fake_serve)
    add_test(NAME browser.whole_hit
             COMMAND ${GDA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/whole_hit_test.mjs $<TARGET_FILE:gda>
                     $<TARGET_FILE:gda_fake_serve> ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
    set_tests_properties(browser.whole_hit PROPERTIES LABELS browser TIMEOUT 120)
    add_test(NAME browser.hit_text
             COMMAND ${GDA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/hit_text_test.mjs $<TARGET_FILE:gda>
                     $<TARGET_FILE:gda_fake_serve> ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
    set_tests_properties(browser.hit_text PROPERTIES LABELS browser TIMEOUT 120)
  endif()
else()
  message(WARNING "browser tests skipped: run scripts/install-deps.sh (needs node, /usr/bin/chromium, playwright-core)")
endif()
