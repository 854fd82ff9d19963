#include "image/video.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace image {

struct VideoWriter::Codec {
  AVFormatContext* format = nullptr;
  AVCodecContext* context = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  bool header = false;  // written: the trailer must follow

  ~Codec() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&context);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

namespace {

// FFmpeg's own messages (the encoder's statistics, the muxer's passes) stay quiet; failures come as VideoError
void quietLibraries() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_level(AV_LOG_QUIET); });
}

std::string averror(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

VideoWriter::VideoWriter(std::string path, const VideoDef& def) : path_(std::move(path)), def_(def) {
  const auto fail = [&](const std::string& why) -> void { throw VideoError("video " + path_ + ": " + why); };
  quietLibraries();
  if (path_.empty()) throw VideoError("video: empty file name");
  if (def.width < 2 || def.width > 8192 || def.height < 2 || def.height > 8192 || def.width % 2 || def.height % 2)
    fail("the image size must be even, 2 to 8192 pixels a side (yuv420p), got " + std::to_string(def.width) + "x" +
         std::to_string(def.height));
  if (def.fps < 1 || def.fps > 240) fail("fps: expected 1 to 240, got " + std::to_string(def.fps));
  if (def.crf < 0 || def.crf > 51) fail("crf: expected 0 to 51, got " + std::to_string(def.crf));
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (std::filesystem::is_directory(path_, ec)) fail("is a folder");
  // the temporary file, named as the project's atomic writers name theirs
  std::vector<char> name(path_.begin(), path_.end());
  for (const char c : std::string(".tmp.XXXXXX")) name.push_back(c);
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) fail(std::string("cannot create a temporary file beside it: ") + std::strerror(errno));
  // mkstemp makes the file 0600: give it a new file's permissions, 0666 less the umask, as every other output
  static const mode_t umask_now = [] {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
  }();
  ::fchmod(fd, 0666 & ~umask_now);
  ::close(fd);
  tmp_ = name.data();

  codec_ = std::make_unique<Codec>();
  Codec& c = *codec_;
  try {
    const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
    if (!encoder) fail("libavcodec has no libx264 encoder (Debian's libavcodec has)");
    int rc = avformat_alloc_output_context2(&c.format, nullptr, "mp4", tmp_.c_str());
    if (rc < 0 || !c.format) fail("cannot make an MP4 muxer: " + averror(rc));
    c.stream = avformat_new_stream(c.format, nullptr);
    c.context = avcodec_alloc_context3(encoder);
    c.frame = av_frame_alloc();
    c.packet = av_packet_alloc();
    if (!c.stream || !c.context || !c.frame || !c.packet) fail("out of memory");
    c.context->width = def.width;
    c.context->height = def.height;
    c.context->time_base = AVRational{1, def.fps};
    c.context->framerate = AVRational{def.fps, 1};
    c.context->pix_fmt = AV_PIX_FMT_YUV420P;
    c.context->gop_size = def.fps;  // a key frame a second, for seeking
    c.context->colorspace = AVCOL_SPC_BT470BG;  // swscale's default conversion: BT.601, limited range
    c.context->color_range = AVCOL_RANGE_MPEG;
    c.context->thread_count = 1;  // one thread per scene worker: the batch runs scenes in parallel already
    if (c.format->oformat->flags & AVFMT_GLOBALHEADER) c.context->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(c.context->priv_data, "preset", def.preset.c_str(), 0);
    av_opt_set(c.context->priv_data, "crf", std::to_string(def.crf).c_str(), 0);
    // libx264's macroblock-tree rate control (on in every preset from veryfast up) reads memory it has not
    // written, so the same frames gave different bytes from run to run; without it the file is a function of the
    // frames (about 18% larger at the same crf)
    av_opt_set(c.context->priv_data, "x264-params", "mbtree=0", 0);
    if ((rc = avcodec_open2(c.context, encoder, nullptr)) < 0) fail("cannot open the H.264 encoder: " + averror(rc));
    avcodec_parameters_from_context(c.stream->codecpar, c.context);
    c.stream->time_base = c.context->time_base;
    if ((rc = avio_open(&c.format->pb, tmp_.c_str(), AVIO_FLAG_WRITE)) < 0) fail("cannot open: " + averror(rc));
    AVDictionary* options = nullptr;
    av_dict_set(&options, "movflags", "+faststart", 0);  // the index before the frames
    rc = avformat_write_header(c.format, &options);
    av_dict_free(&options);
    if (rc < 0) fail("cannot write the header: " + averror(rc));
    c.header = true;
    c.frame->format = AV_PIX_FMT_YUV420P;
    c.frame->width = def.width;
    c.frame->height = def.height;
    if ((rc = av_frame_get_buffer(c.frame, 0)) < 0) fail("cannot allocate a frame: " + averror(rc));
    c.sws = sws_getContext(def.width, def.height, AV_PIX_FMT_RGB24, def.width, def.height, AV_PIX_FMT_YUV420P,
                           SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!c.sws) fail("cannot make the RGB to YUV conversion");
  } catch (...) {
    codec_.reset();
    std::remove(tmp_.c_str());
    throw;
  }
}

VideoWriter::~VideoWriter() {
  codec_.reset();
  if (!finished_ && !tmp_.empty()) std::remove(tmp_.c_str());
}

void VideoWriter::drain(bool flush) {
  Codec& c = *codec_;
  for (;;) {
    const int rc = avcodec_receive_packet(c.context, c.packet);
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
    if (rc < 0) throw VideoError("video " + path_ + ": encoding failed: " + averror(rc));
    if (c.packet->duration == 0) c.packet->duration = 1;  // one frame: the muxer then keeps the last frame too
    av_packet_rescale_ts(c.packet, c.context->time_base, c.stream->time_base);
    c.packet->stream_index = c.stream->index;
    const int w = av_interleaved_write_frame(c.format, c.packet);
    if (w < 0) throw VideoError("video " + path_ + ": cannot write: " + averror(w));
  }
  (void)flush;
}

void VideoWriter::addFrame(const RgbImage& image) {
  if (finished_) throw VideoError("video " + path_ + ": finished already");
  if (image.width != def_.width || image.height != def_.height)
    throw VideoError("video " + path_ + ": frame size: expected " + std::to_string(def_.width) + "x" +
                     std::to_string(def_.height) + ", got " + std::to_string(image.width) + "x" +
                     std::to_string(image.height));
  Codec& c = *codec_;
  int rc = av_frame_make_writable(c.frame);
  if (rc < 0) throw VideoError("video " + path_ + ": " + averror(rc));
  const std::uint8_t* src[1] = {image.pixels.data()};
  const int stride[1] = {3 * image.width};
  sws_scale(c.sws, src, stride, 0, image.height, c.frame->data, c.frame->linesize);
  c.frame->pts = frames_;
  if ((rc = avcodec_send_frame(c.context, c.frame)) < 0)
    throw VideoError("video " + path_ + ": encoding failed: " + averror(rc));
  ++frames_;
  drain(false);
}

void VideoWriter::finish() {
  if (finished_) throw VideoError("video " + path_ + ": finished already");
  if (frames_ == 0) throw VideoError("video " + path_ + ": no frames");
  Codec& c = *codec_;
  int rc = avcodec_send_frame(c.context, nullptr);
  if (rc < 0) throw VideoError("video " + path_ + ": encoding failed: " + averror(rc));
  drain(true);
  if ((rc = av_write_trailer(c.format)) < 0) throw VideoError("video " + path_ + ": cannot finish: " + averror(rc));
  c.header = false;
  codec_.reset();  // closes the file
  const int fd = ::open(tmp_.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw VideoError("video " + path_ + ": cannot rename into place: " + std::strerror(errno));
  finished_ = true;
}

}  // namespace image
