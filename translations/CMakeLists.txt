# translations: northfinder_en.ts and northfinder_zh_CN.ts (qt_add_lupdate / qt_add_translations),
# added with the GUI and translation issues.
