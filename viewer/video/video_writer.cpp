#include "viewer/video/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "viewer/video/video_encoder_names.h"

namespace nb::viewer::video {

namespace {

std::string avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

}  // namespace

struct VideoWriter::Ffmpeg {
    VideoOptions options;
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* scale = nullptr;
    std::int64_t frames = 0;
    bool finished = false;

    ~Ffmpeg() {
        sws_freeContext(scale);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&codec);
        if (format) {
            if (format->pb)
                avio_closep(&format->pb);
            avformat_free_context(format);
        }
    }

    // Sends `input` (nullptr: flush) and writes every packet the encoder has ready.
    bool encode(const AVFrame* input, std::string& error) {
        int code = avcodec_send_frame(codec, input);
        if (code < 0) {
            error = "encoding frame " + std::to_string(frames) + ": " + avError(code);
            return false;
        }
        for (;;) {
            code = avcodec_receive_packet(codec, packet);
            if (code == AVERROR(EAGAIN) || code == AVERROR_EOF)
                return true;
            if (code < 0) {
                error = "encoding: " + avError(code);
                return false;
            }
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            code = av_interleaved_write_frame(format, packet);  // takes the packet's data
            if (code < 0) {
                error = "writing " + options.path + ": " + avError(code);
                return false;
            }
        }
    }

    bool open(std::string& error) {
        const VideoCodec kind = *codecForPath(options.path);
        const AVCodec* encoder = avcodec_find_encoder_by_name(encoderName(kind));
        if (!encoder) {
            error = std::string("this libavcodec has no ") + encoderName(kind) + " encoder";
            return false;
        }
        int code =
            avformat_alloc_output_context2(&format, nullptr, muxerName(kind), options.path.c_str());
        if (code < 0 || !format) {
            error = "cannot make a " + std::string(muxerName(kind)) + " file: " + avError(code);
            return false;
        }
        stream = avformat_new_stream(format, nullptr);
        codec = avcodec_alloc_context3(encoder);
        frame = av_frame_alloc();
        packet = av_packet_alloc();
        if (!stream || !codec || !frame || !packet) {
            error = "out of memory opening the video encoder";
            return false;
        }
        codec->width = options.widthPx;
        codec->height = options.heightPx;
        codec->time_base = AVRational{1, options.fps};
        codec->framerate = AVRational{options.fps, 1};
        codec->pix_fmt = AV_PIX_FMT_YUV420P;
        codec->gop_size = 2 * options.fps;
        // What libswscale's default RGB -> YUV conversion produces (BT.601, limited range),
        // so players convert back to the colours rendered.
        codec->colorspace = AVCOL_SPC_SMPTE170M;
        codec->color_range = AVCOL_RANGE_MPEG;
        if (format->oformat->flags & AVFMT_GLOBALHEADER)
            codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        AVDictionary* settings = nullptr;
        if (kind == VideoCodec::H264) {
            // Near-transparent quality for flat shaded geometry; "veryfast" keeps the
            // encoder cheaper than rendering the frame in software.
            av_dict_set(&settings, "crf", "18", 0);
            av_dict_set(&settings, "preset", "veryfast", 0);
        } else {
            // Constant quality (b:v 0 with crf), the real-time speed settings of libvpx.
            av_dict_set(&settings, "crf", "24", 0);
            av_dict_set(&settings, "b", "0", 0);
            av_dict_set(&settings, "deadline", "realtime", 0);
            av_dict_set(&settings, "cpu-used", "8", 0);
            av_dict_set(&settings, "row-mt", "1", 0);
        }
        code = avcodec_open2(codec, encoder, &settings);
        av_dict_free(&settings);
        if (code < 0) {
            error =
                std::string("cannot open the ") + codecName(kind) + " encoder: " + avError(code);
            return false;
        }
        code = avcodec_parameters_from_context(stream->codecpar, codec);
        if (code < 0) {
            error = "video stream parameters: " + avError(code);
            return false;
        }
        stream->time_base = codec->time_base;
        stream->avg_frame_rate = codec->framerate;
        frame->format = codec->pix_fmt;
        frame->width = codec->width;
        frame->height = codec->height;
        code = av_frame_get_buffer(frame, 0);
        if (code < 0) {
            error = "video frame buffer: " + avError(code);
            return false;
        }
        scale = sws_getContext(options.widthPx, options.heightPx, AV_PIX_FMT_RGBA, options.widthPx,
                               options.heightPx, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr,
                               nullptr);
        if (!scale) {
            error = "cannot convert RGBA to yuv420p (libswscale)";
            return false;
        }
        code = avio_open(&format->pb, options.path.c_str(), AVIO_FLAG_WRITE);
        if (code < 0) {
            error = "cannot write " + options.path + ": " + avError(code);
            return false;
        }
        code = avformat_write_header(format, nullptr);
        if (code < 0) {
            error = "writing the header of " + options.path + ": " + avError(code);
            return false;
        }
        return true;
    }
};

VideoWriter::VideoWriter(const VideoOptions& options) : _ffmpeg(std::make_unique<Ffmpeg>()) {
    _ffmpeg->options = options;
}

VideoWriter::~VideoWriter() = default;

std::unique_ptr<VideoWriter> VideoWriter::create(const VideoOptions& options, std::string& error) {
    if (!options.validate(error))
        return nullptr;
    // FFmpeg's own log (libx264's statistics at the end of every file) only for errors;
    // failures reach the caller through `error`.
    av_log_set_level(AV_LOG_ERROR);
    std::unique_ptr<VideoWriter> writer(new VideoWriter(options));
    if (!writer->_ffmpeg->open(error))
        return nullptr;
    return writer;
}

bool VideoWriter::write(const render::RgbaImage& image, std::string& error) {
    Ffmpeg& f = *_ffmpeg;
    if (f.finished) {
        error = "the video " + f.options.path + " is finished already";
        return false;
    }
    if (image.width != f.options.widthPx || image.height != f.options.heightPx ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4) {
        error = "a frame of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                " for a video of " + std::to_string(f.options.widthPx) + "x" +
                std::to_string(f.options.heightPx);
        return false;
    }
    const int code = av_frame_make_writable(f.frame);
    if (code < 0) {
        error = "video frame: " + avError(code);
        return false;
    }
    const std::uint8_t* source[1] = {image.pixels.data()};
    const int sourceStride[1] = {image.width * 4};
    sws_scale(f.scale, source, sourceStride, 0, image.height, f.frame->data, f.frame->linesize);
    f.frame->pts = f.frames;
    if (!f.encode(f.frame, error))
        return false;
    ++f.frames;
    return true;
}

bool VideoWriter::finish(std::string& error) {
    Ffmpeg& f = *_ffmpeg;
    if (f.finished)
        return true;
    f.finished = true;
    if (!f.encode(nullptr, error))
        return false;
    int code = av_write_trailer(f.format);
    if (code < 0) {
        error = "writing the trailer of " + f.options.path + ": " + avError(code);
        return false;
    }
    code = avio_closep(&f.format->pb);
    if (code < 0) {
        error = "closing " + f.options.path + ": " + avError(code);
        return false;
    }
    return true;
}

std::int64_t VideoWriter::framesWritten() const {
    return _ffmpeg->frames;
}

const VideoOptions& VideoWriter::options() const {
    return _ffmpeg->options;
}

}  // namespace nb::viewer::video
