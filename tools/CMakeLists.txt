# Developer tools that are not shipped.
add_subdirectory(screenshots)
