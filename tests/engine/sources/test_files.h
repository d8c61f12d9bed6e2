#pragma once

// Helpers that write small input files into a fresh temporary folder for the source tests.

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace sherlock::testing {

/// A fresh, empty folder under the system's temp dir, removed when the object goes.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& file) const { return (path_ / file).string(); }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// An 8-bit colour PNG of one colour (given as r, g, b).
inline void WriteRgbPng(const std::string& path, int w, int h, uint8_t r, uint8_t g, uint8_t b) {
  cv::imwrite(path, cv::Mat(h, w, CV_8UC3, cv::Scalar(b, g, r)));
}

/// A 16-bit depth PNG with every pixel `value`.
inline void WriteDepthPng(const std::string& path, int w, int h, uint16_t value) {
  cv::imwrite(path, cv::Mat(h, w, CV_16UC1, cv::Scalar(value)));
}

}  // namespace sherlock::testing
