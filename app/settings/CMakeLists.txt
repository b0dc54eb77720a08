# nf_settings: the user's settings (QSettings, with their migrations) and the translation loader.
add_library(nf_settings STATIC
  app_settings.cpp app_settings.h
  stored_characterisation.cpp stored_characterisation.h
  translation_loader.cpp translation_loader.h
)
target_include_directories(nf_settings PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_settings PUBLIC nf_archive nf_devices nf_core Qt6::Core)
