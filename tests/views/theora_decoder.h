#pragma once
// A minimal Ogg Theora decoder for tests (libogg + libtheoradec, which VTK's Ogg Theora writer
// itself builds on): the frame count, picture size and each frame's luma plane, top row first.
#include <ogg/ogg.h>
#include <theora/theoradec.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ms::test {

struct DecodedVideo {
  int width = 0;
  int height = 0;
  std::vector<std::vector<std::uint8_t>> luma;  // one plane per decoded frame, width x height, top row first
  std::string error;                            // empty: the whole stream decoded
};

inline DecodedVideo decodeTheora(const std::filesystem::path& path) {
  DecodedVideo video;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    video.error = "cannot open " + path.string();
    return video;
  }
  ogg_sync_state sync;
  ogg_sync_init(&sync);
  ogg_stream_state stream;
  bool streamOpen = false;
  th_info info;
  th_info_init(&info);
  th_comment comment;
  th_comment_init(&comment);
  th_setup_info* setup = nullptr;
  th_dec_ctx* decoder = nullptr;
  auto decodeFrame = [&](ogg_packet& packet) {
    ogg_int64_t granule = 0;
    const int result = th_decode_packetin(decoder, &packet, &granule);
    if (result != 0 && result != TH_DUPFRAME) {
      video.error = "a video packet did not decode (" + std::to_string(result) + ")";
      return;
    }
    th_ycbcr_buffer planes;
    th_decode_ycbcr_out(decoder, planes);
    std::vector<std::uint8_t> frame(static_cast<std::size_t>(info.pic_width) * info.pic_height);
    for (unsigned y = 0; y < info.pic_height; ++y) {
      const unsigned char* row = planes[0].data + static_cast<std::ptrdiff_t>(info.pic_y + y) * planes[0].stride + info.pic_x;
      std::copy(row, row + info.pic_width, frame.begin() + static_cast<std::ptrdiff_t>(y) * info.pic_width);
    }
    video.luma.push_back(std::move(frame));
  };
  while (video.error.empty() && in) {
    char* buffer = ogg_sync_buffer(&sync, 65536);
    in.read(buffer, 65536);
    ogg_sync_wrote(&sync, static_cast<long>(in.gcount()));
    ogg_page page;
    while (video.error.empty() && ogg_sync_pageout(&sync, &page) == 1) {
      if (!streamOpen) {
        ogg_stream_init(&stream, ogg_page_serialno(&page));
        streamOpen = true;
      }
      if (ogg_page_serialno(&page) != stream.serialno) continue;
      ogg_stream_pagein(&stream, &page);
      ogg_packet packet;
      while (video.error.empty() && ogg_stream_packetout(&stream, &packet) == 1) {
        if (decoder == nullptr) {
          const int header = th_decode_headerin(&info, &comment, &setup, &packet);
          if (header > 0) continue;
          if (header < 0) {
            video.error = "not a Theora stream (header " + std::to_string(header) + ")";
            break;
          }
          decoder = th_decode_alloc(&info, setup);  // header == 0: this packet is the first frame
          video.width = static_cast<int>(info.pic_width);
          video.height = static_cast<int>(info.pic_height);
        }
        decodeFrame(packet);
      }
    }
  }
  if (video.error.empty() && decoder == nullptr) video.error = "no Theora frames in " + path.string();
  if (decoder != nullptr) th_decode_free(decoder);
  th_setup_free(setup);
  th_comment_clear(&comment);
  th_info_clear(&info);
  if (streamOpen) ogg_stream_clear(&stream);
  ogg_sync_clear(&sync);
  return video;
}

}  // namespace ms::test
