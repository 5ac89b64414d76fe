# The analysis package dem2d (pure Python; docs/python.md). Installed where Debian's python3 finds
# the packages of a /usr prefix; the installed tools/dem-post/dem_plot.py (<prefix>/share/dem2d)
# looks for it in <prefix>/lib/python3/dist-packages, then on Python's own path.
set(DEM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "where `cmake --install` puts the dem2d Python package, relative to the prefix")
install(DIRECTORY dem2d DESTINATION ${DEM_PYTHON_INSTALL_DIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
