// Videos: H.264 in yuv420p with the index at the front, as many frames as given, decoding to what was encoded;
// bad settings refused, nothing left behind by an unfinished video.
#include <catch2/catch.hpp>

#include <filesystem>

#include "image/video.h"
#include "tests/image/video_probe.h"
#include "tests/io/io_test_util.h"

namespace {

// a dark background with a bright square moving right one step per frame
image::RgbImage frameAt(int k, int w, int h) {
  image::RgbImage im;
  im.resize(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool square = x >= 4 + 2 * k && x < 20 + 2 * k && y >= 12 && y < 28;
      std::uint8_t* p = im.at(x, y);
      p[0] = square ? 230 : 30, p[1] = square ? 200 : 60, p[2] = square ? 40 : 90;
    }
  return im;
}

}  // namespace

TEST_CASE("a video holds every frame given, as H.264 in yuv420p with its index at the front", "[image][video]") {
  io_test::ScratchDir dir("video");
  const std::string path = (dir.path() / "clip.mp4").string();
  image::VideoDef def;
  def.width = 64, def.height = 48, def.fps = 25;
  {
    image::VideoWriter video(path, def);
    for (int k = 0; k < 20; ++k) video.addFrame(frameAt(k, 64, 48));
    CHECK(video.frames() == 20);
    CHECK_FALSE(std::filesystem::exists(path));  // complete or absent
    video.finish();
  }
  REQUIRE(std::filesystem::exists(path));
  const auto info = video_test::probe(path);
  CHECK(info.at("codec_name") == "h264");
  CHECK(info.at("pix_fmt") == "yuv420p");
  CHECK(info.at("width") == "64");
  CHECK(info.at("height") == "48");
  CHECK(info.at("r_frame_rate") == "25/1");
  CHECK(info.at("nb_read_frames") == "20");
  CHECK(video_test::indexAtFront(io_test::readText(path)));
  for (int k : {0, 7, 19}) {
    const image::RgbImage decoded = video_test::decodeFrame(path, k, 64, 48);
    REQUIRE(decoded.width == 64);
    // lossy, but close: the square is where frame k put it
    CHECK(video_test::meanAbsDifference(decoded, frameAt(k, 64, 48)) < 4.0);
    CHECK(video_test::meanAbsDifference(decoded, frameAt(k + 4, 64, 48)) > 4.0);
  }
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    CHECK(e.path().filename() == "clip.mp4");  // no temporary left
}

TEST_CASE("a video writer refuses odd sizes, bad rates and frames of another size", "[image][video]") {
  io_test::ScratchDir dir("video_bad");
  const std::string path = (dir.path() / "v.mp4").string();
  image::VideoDef odd;
  odd.width = 63;
  CHECK_THROWS_WITH(image::VideoWriter(path, odd), Catch::Contains("must be even") && Catch::Contains(path));
  image::VideoDef fast;
  fast.fps = 1000;
  CHECK_THROWS_WITH(image::VideoWriter(path, fast), Catch::Contains("fps: expected 1 to 240, got 1000"));
  image::VideoDef def;
  def.width = 32, def.height = 32;
  image::VideoWriter video(path, def);
  CHECK_THROWS_WITH(video.addFrame(frameAt(0, 64, 48)), Catch::Contains("expected 32x32, got 64x48"));
  CHECK_THROWS_WITH(video.finish(), Catch::Contains("no frames"));
}

TEST_CASE("a video destroyed before it is finished leaves nothing behind", "[image][video]") {
  io_test::ScratchDir dir("video_unfinished");
  const std::string path = (dir.path() / "v.mp4").string();
  {
    image::VideoDef def;
    def.width = 64, def.height = 48;
    image::VideoWriter video(path, def);
    video.addFrame(frameAt(0, 64, 48));
  }
  CHECK(std::filesystem::is_empty(dir.path()));
}
