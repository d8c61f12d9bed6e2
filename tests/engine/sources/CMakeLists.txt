sherlock_test(sources_test SOURCES real_data_test.cc tum_sequence_test.cc bad_input_test.cc
              open_source_test.cc
              LIBS sherlock::engine opencv_core opencv_imgcodecs)
target_include_directories(sources_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
