# northfinder-screenshots: the documentation's screenshots from the real window (not installed).
add_executable(northfinder-screenshots main.cpp screenshots.cpp screenshots.h job_screenshot.cpp job_screenshot.h
  screenshot_steps.cpp screenshot_steps.h)
target_link_libraries(northfinder-screenshots PRIVATE nf_ui nf_station nf_settings nf_translations Qt6::Widgets)
