// Helpers of the video tests: what ffprobe says of a video, one frame decoded by ffmpeg, and where the MP4 index
// sits. Debian's ffmpeg package provides both programs (tools/install_deps.sh --tests).
#pragma once

#include <cstdio>
#include <map>
#include <sstream>
#include <string>

#include "image/image.h"

namespace video_test {

/// The output of a shell command (empty when it cannot run).
inline std::string run(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[65536];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

/// ffprobe's key=value lines for the first video stream: codec_name, pix_fmt, width, height, r_frame_rate and
/// nb_read_frames (frames counted by decoding).
inline std::map<std::string, std::string> probe(const std::string& path) {
  std::map<std::string, std::string> out;
  std::istringstream lines(run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                               "stream=codec_name,pix_fmt,width,height,r_frame_rate,nb_read_frames -of default=nw=1 '" +
                               path + "' 2>/dev/null"));
  for (std::string line; std::getline(lines, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return out;
}

/// Frame `index` (0-based) of the video, decoded to RGB by ffmpeg; empty when it cannot be decoded.
inline image::RgbImage decodeFrame(const std::string& path, int index, int width, int height) {
  const std::string raw = run("ffmpeg -v error -i '" + path + "' -vf 'select=eq(n\\," + std::to_string(index) +
                              ")' -vframes 1 -f rawvideo -pix_fmt rgb24 - 2>/dev/null");
  image::RgbImage out;
  if (raw.size() != static_cast<std::size_t>(width) * height * 3) return out;
  out.resize(width, height);
  std::copy(raw.begin(), raw.end(), out.pixels.begin());
  return out;
}

/// The mean absolute difference of two images of one size, per channel value (0 to 255).
inline double meanAbsDifference(const image::RgbImage& a, const image::RgbImage& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(int(a.pixels[i]) - int(b.pixels[i]));
  return a.pixels.empty() ? 255.0 : sum / static_cast<double>(a.pixels.size());
}

/// True when the MP4's index (the 'moov' atom) comes before its frames (the 'mdat' atom): a player can start it
/// before the whole file has loaded.
inline bool indexAtFront(const std::string& bytes) {
  const auto moov = bytes.find("moov"), mdat = bytes.find("mdat");
  return moov != std::string::npos && mdat != std::string::npos && moov < mdat;
}

}  // namespace video_test
