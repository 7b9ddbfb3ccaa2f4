#include "decoded_video.h"

#include <algorithm>
#include <memory>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace nb::testsupport {

namespace {

struct Decoder {
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    ~Decoder() {
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        avformat_close_input(&format);
    }
};

viewer::render::RgbaImage toRgba(const AVFrame& frame) {
    viewer::render::RgbaImage image;
    image.width = frame.width;
    image.height = frame.height;
    image.pixels.assign(std::size_t(frame.width) * std::size_t(frame.height) * 4, 255);
    SwsContext* scale =
        sws_getContext(frame.width, frame.height, AVPixelFormat(frame.format), frame.width,
                       frame.height, AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
    std::uint8_t* target[1] = {image.pixels.data()};
    const int stride[1] = {frame.width * 4};
    sws_scale(scale, frame.data, frame.linesize, 0, frame.height, target, stride);
    sws_freeContext(scale);
    return image;
}

}  // namespace

bool decodeVideo(const std::string& path, const std::vector<std::int64_t>& pick,
                 DecodedVideo& video, std::string& error) {
    Decoder d;
    if (avformat_open_input(&d.format, path.c_str(), nullptr, nullptr) < 0) {
        error = "libavformat cannot open " + path;
        return false;
    }
    if (avformat_find_stream_info(d.format, nullptr) < 0) {
        error = "no stream information in " + path;
        return false;
    }
    const AVCodec* decoder = nullptr;
    const int index = av_find_best_stream(d.format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    if (index < 0 || !decoder) {
        error = "no video stream with a decoder in " + path;
        return false;
    }
    const AVStream* stream = d.format->streams[index];
    d.codec = avcodec_alloc_context3(decoder);
    if (avcodec_parameters_to_context(d.codec, stream->codecpar) < 0 ||
        avcodec_open2(d.codec, decoder, nullptr) < 0) {
        error = "cannot open the decoder of " + path;
        return false;
    }
    video.codec = decoder->name;
    video.container = d.format->iformat->name;
    video.width = stream->codecpar->width;
    video.height = stream->codecpar->height;
    video.frameRateNum = stream->avg_frame_rate.num;
    video.frameRateDen = stream->avg_frame_rate.den;
    d.frame = av_frame_alloc();
    d.packet = av_packet_alloc();
    auto receive = [&]() {
        while (avcodec_receive_frame(d.codec, d.frame) == 0) {
            video.last = toRgba(*d.frame);
            if (video.frames == 0)
                video.first = video.last;
            if (std::find(pick.begin(), pick.end(), video.frames) != pick.end())
                video.picked[video.frames] = video.last;
            ++video.frames;
        }
    };
    while (av_read_frame(d.format, d.packet) >= 0) {
        if (d.packet->stream_index == index && avcodec_send_packet(d.codec, d.packet) == 0)
            receive();
        av_packet_unref(d.packet);
    }
    avcodec_send_packet(d.codec, nullptr);
    receive();
    return true;
}

}  // namespace nb::testsupport
