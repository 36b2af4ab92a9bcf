list(APPEND UI_SOURCES view/CloudView.cpp view/CloudView.h MainWindow.cpp MainWindow.h)
