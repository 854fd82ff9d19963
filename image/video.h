// Videos: RGB frames encoded as H.264 (libx264 through libavcodec) in yuv420p, in an MP4 file whose index (the
// moov atom) comes before the frames, so that players and browsers start it before it has loaded.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "image/image.h"

namespace image {

/// A video that could not be made or written; the message names the file.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a video is encoded. Plain definition; VideoWriter's constructor validates it.
struct VideoDef {
  int width = 640;   ///< pixels, even, 2 to 8192 (yuv420p halves the colour resolution)
  int height = 480;  ///< pixels, even, 2 to 8192
  int fps = 30;      ///< frames per second, 1 to 240
  int crf = 18;      ///< x264's constant rate factor: 0 lossless to 51; 18 is visually lossless
  std::string preset = "veryfast";  ///< x264's speed preset (ultrafast ... veryslow)
};

/// Writes one MP4 video frame by frame. It is complete or absent: the frames go to a temporary file beside the
/// path ("PATH.tmp.XXXXXX", which io::removeStaleTemporaries sweeps), and finish() renames it into place; a writer
/// destroyed before finish() removes it.
class VideoWriter {
 public:
  /// Opens the encoder and the temporary file. @throws VideoError naming the path or the setting at fault.
  VideoWriter(std::string path, const VideoDef& def);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Encodes the next frame, shown for 1 / fps s. Allocates nothing once running.
  /// @throws VideoError for an image of another size or an encoder failure.
  void addFrame(const RgbImage& frame);
  /// Flushes the encoder, writes the index at the front and renames the file into place; once only. A video
  /// without frames is refused. @throws VideoError naming the path.
  void finish();
  /// The frames added so far.
  long frames() const { return frames_; }
  /// The final path.
  const std::string& path() const { return path_; }

 private:
  struct Codec;
  void drain(bool flush);
  std::string path_, tmp_;
  VideoDef def_;
  std::unique_ptr<Codec> codec_;
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace image
