/* The rig's serial protocol, versions 1 and 2: see rig_protocol.h and docs/RIG_PROTOCOL.md. */
#include "rig_protocol.h"

/* Table of the CRC of every byte value (poly 0x1021, MSB first); in flash on the AVR. */
#ifdef __AVR__
#include <avr/pgmspace.h>
#define RIG_TABLE_ATTR PROGMEM
#define RIG_TABLE(i) pgm_read_word(&crc_table[(i)])
#else
#define RIG_TABLE_ATTR
#define RIG_TABLE(i) crc_table[(i)]
#endif
static const uint16_t crc_table[256] RIG_TABLE_ATTR = {
  0x0000, 0x1021, 0x2042, 0x3063, 0x4084, 0x50A5, 0x60C6, 0x70E7,
  0x8108, 0x9129, 0xA14A, 0xB16B, 0xC18C, 0xD1AD, 0xE1CE, 0xF1EF,
  0x1231, 0x0210, 0x3273, 0x2252, 0x52B5, 0x4294, 0x72F7, 0x62D6,
  0x9339, 0x8318, 0xB37B, 0xA35A, 0xD3BD, 0xC39C, 0xF3FF, 0xE3DE,
  0x2462, 0x3443, 0x0420, 0x1401, 0x64E6, 0x74C7, 0x44A4, 0x5485,
  0xA56A, 0xB54B, 0x8528, 0x9509, 0xE5EE, 0xF5CF, 0xC5AC, 0xD58D,
  0x3653, 0x2672, 0x1611, 0x0630, 0x76D7, 0x66F6, 0x5695, 0x46B4,
  0xB75B, 0xA77A, 0x9719, 0x8738, 0xF7DF, 0xE7FE, 0xD79D, 0xC7BC,
  0x48C4, 0x58E5, 0x6886, 0x78A7, 0x0840, 0x1861, 0x2802, 0x3823,
  0xC9CC, 0xD9ED, 0xE98E, 0xF9AF, 0x8948, 0x9969, 0xA90A, 0xB92B,
  0x5AF5, 0x4AD4, 0x7AB7, 0x6A96, 0x1A71, 0x0A50, 0x3A33, 0x2A12,
  0xDBFD, 0xCBDC, 0xFBBF, 0xEB9E, 0x9B79, 0x8B58, 0xBB3B, 0xAB1A,
  0x6CA6, 0x7C87, 0x4CE4, 0x5CC5, 0x2C22, 0x3C03, 0x0C60, 0x1C41,
  0xEDAE, 0xFD8F, 0xCDEC, 0xDDCD, 0xAD2A, 0xBD0B, 0x8D68, 0x9D49,
  0x7E97, 0x6EB6, 0x5ED5, 0x4EF4, 0x3E13, 0x2E32, 0x1E51, 0x0E70,
  0xFF9F, 0xEFBE, 0xDFDD, 0xCFFC, 0xBF1B, 0xAF3A, 0x9F59, 0x8F78,
  0x9188, 0x81A9, 0xB1CA, 0xA1EB, 0xD10C, 0xC12D, 0xF14E, 0xE16F,
  0x1080, 0x00A1, 0x30C2, 0x20E3, 0x5004, 0x4025, 0x7046, 0x6067,
  0x83B9, 0x9398, 0xA3FB, 0xB3DA, 0xC33D, 0xD31C, 0xE37F, 0xF35E,
  0x02B1, 0x1290, 0x22F3, 0x32D2, 0x4235, 0x5214, 0x6277, 0x7256,
  0xB5EA, 0xA5CB, 0x95A8, 0x8589, 0xF56E, 0xE54F, 0xD52C, 0xC50D,
  0x34E2, 0x24C3, 0x14A0, 0x0481, 0x7466, 0x6447, 0x5424, 0x4405,
  0xA7DB, 0xB7FA, 0x8799, 0x97B8, 0xE75F, 0xF77E, 0xC71D, 0xD73C,
  0x26D3, 0x36F2, 0x0691, 0x16B0, 0x6657, 0x7676, 0x4615, 0x5634,
  0xD94C, 0xC96D, 0xF90E, 0xE92F, 0x99C8, 0x89E9, 0xB98A, 0xA9AB,
  0x5844, 0x4865, 0x7806, 0x6827, 0x18C0, 0x08E1, 0x3882, 0x28A3,
  0xCB7D, 0xDB5C, 0xEB3F, 0xFB1E, 0x8BF9, 0x9BD8, 0xABBB, 0xBB9A,
  0x4A75, 0x5A54, 0x6A37, 0x7A16, 0x0AF1, 0x1AD0, 0x2AB3, 0x3A92,
  0xFD2E, 0xED0F, 0xDD6C, 0xCD4D, 0xBDAA, 0xAD8B, 0x9DE8, 0x8DC9,
  0x7C26, 0x6C07, 0x5C64, 0x4C45, 0x3CA2, 0x2C83, 0x1CE0, 0x0CC1,
  0xEF1F, 0xFF3E, 0xCF5D, 0xDF7C, 0xAF9B, 0xBFBA, 0x8FD9, 0x9FF8,
  0x6E17, 0x7E36, 0x4E55, 0x5E74, 0x2E93, 0x3EB2, 0x0ED1, 0x1EF0};

uint16_t rig_crc16_update(uint16_t crc, uint8_t byte) {
  return (uint16_t)((uint16_t)(crc << 8) ^ RIG_TABLE((uint8_t)((crc >> 8) ^ byte)));
}

uint16_t rig_crc16(const uint8_t* data, size_t n) {
  uint16_t crc = 0xFFFFu;
  size_t i;
  for (i = 0; i < n; ++i) crc = rig_crc16_update(crc, data[i]);
  return crc;
}

int rig_payload_len(uint8_t version, uint8_t type) {
  if (version < RIG_VERSION_MIN || version > RIG_VERSION) return -1;
  switch (type) {
    case RIG_T_STATES: return RIG_LEN_STATES;
    case RIG_T_DUTY: return RIG_LEN_DUTY;
    case RIG_T_CONFIG: return RIG_LEN_CONFIG;
    case RIG_T_STATUS:
      return version == 1u ? RIG_LEN_STATUS_V1 : RIG_LEN_STATUS;
    default: return -1;
  }
}

uint8_t rig_layout_version(uint8_t type, uint8_t len) {
  uint8_t v;
  for (v = RIG_VERSION_MIN; v <= RIG_VERSION; ++v)
    if (rig_payload_len(v, type) == (int)len) return v;
  return 0;
}

size_t rig_encode(uint8_t* out, size_t cap, uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t len) {
  size_t i, n = (size_t)len + RIG_OVERHEAD;
  uint16_t crc;
  const uint8_t version = type > 0x0Fu ? 0u : rig_layout_version(type, len);
  if (version == 0u || cap < n) return 0;
  out[0] = RIG_SOF;
  out[1] = (uint8_t)((version << 4) | type);
  out[2] = len;
  out[3] = seq;
  for (i = 0; i < len; ++i) out[RIG_HEADER + i] = payload[i];
  crc = rig_crc16(out + 1, (size_t)len + 3u);
  out[RIG_HEADER + len] = (uint8_t)(crc >> 8);
  out[RIG_HEADER + len + 1u] = (uint8_t)(crc & 0xFFu);
  return n;
}

size_t rig_encode_states(uint8_t* out, size_t cap, uint8_t seq, uint8_t valve_bits) {
  return rig_encode(out, cap, RIG_T_STATES, seq, &valve_bits, RIG_LEN_STATES);
}

size_t rig_encode_duty(uint8_t* out, size_t cap, uint8_t seq, const uint8_t duty[RIG_VALVES]) {
  return rig_encode(out, cap, RIG_T_DUTY, seq, duty, RIG_LEN_DUTY);
}

static void put16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)(v >> 8);
  p[1] = (uint8_t)(v & 0xFFu);
}

static uint16_t get16(const uint8_t* p) { return (uint16_t)(((uint16_t)p[0] << 8) | p[1]); }

size_t rig_encode_config(uint8_t* out, size_t cap, uint8_t seq, const struct rig_config* cfg) {
  uint8_t b[RIG_LEN_CONFIG];
  put16(b, cfg->pwm_period_100us);
  put16(b + 2, cfg->watchdog_ms);
  return rig_encode(out, cap, RIG_T_CONFIG, seq, b, RIG_LEN_CONFIG);
}

uint8_t rig_pack_status(uint8_t b[RIG_LEN_STATUS], const struct rig_status* st) {
  uint8_t i, channels;
  if (st->version == 1u)
    channels = RIG_ADC_CHANNELS_V1;
  else if (st->version == 2u)
    channels = RIG_ADC_CHANNELS;
  else
    return 0;
  b[0] = st->flags;
  b[1] = st->valves;
  put16(b + 2, st->commands_ok);
  put16(b + 4, st->crc_errors);
  put16(b + 6, st->frame_errors);
  put16(b + 8, st->watchdog_trips);
  put16(b + 10, st->seq_gaps);
  for (i = 0; i < channels; ++i) put16(b + 12 + 2 * i, st->adc[i]);
  return (uint8_t)(12u + 2u * channels);
}

size_t rig_encode_status(uint8_t* out, size_t cap, uint8_t seq, const struct rig_status* st) {
  uint8_t b[RIG_LEN_STATUS];
  const uint8_t len = rig_pack_status(b, st);
  return len == 0u ? 0u : rig_encode(out, cap, RIG_T_STATUS, seq, b, len);
}

int rig_decode_status(const struct rig_frame* f, struct rig_status* st) {
  const uint8_t* b = f->payload;
  uint8_t i, channels;
  if (f->type != RIG_T_STATUS || (int)f->len != rig_payload_len(f->version, RIG_T_STATUS)) return -1;
  channels = f->version == 1u ? RIG_ADC_CHANNELS_V1 : RIG_ADC_CHANNELS;
  st->version = f->version;
  st->flags = b[0];
  st->valves = b[1];
  st->commands_ok = get16(b + 2);
  st->crc_errors = get16(b + 4);
  st->frame_errors = get16(b + 6);
  st->watchdog_trips = get16(b + 8);
  st->seq_gaps = get16(b + 10);
  for (i = 0; i < RIG_ADC_CHANNELS; ++i) st->adc[i] = i < channels ? get16(b + 12 + 2 * i) : 0u;
  return 0;
}

int rig_decode_config(const struct rig_frame* f, struct rig_config* cfg) {
  if (f->type != RIG_T_CONFIG || (int)f->len != rig_payload_len(f->version, RIG_T_CONFIG)) return -1;
  cfg->pwm_period_100us = get16(f->payload);
  cfg->watchdog_ms = get16(f->payload + 2);
  return 0;
}

void rig_parser_init(struct rig_parser* p) {
  p->pos = 0;
  p->need = 0;
  p->frame.version = 0;
  p->frame.type = 0;
  p->frame.seq = 0;
  p->frame.len = 0;
  p->frames = p->crc_errors = p->header_errors = p->skipped = 0;
}

/* Removes the first n held bytes. */
static void drop(struct rig_parser* p, uint8_t n) {
  uint8_t i;
  for (i = n; i < p->pos; ++i) p->buf[i - n] = p->buf[i];
  p->pos = (uint8_t)(p->pos - n);
  p->need = 0;
}

enum rig_event rig_parser_next(struct rig_parser* p) {
  for (;;) {
    uint8_t i = 0, need, vt;
    int len;
    uint16_t crc;
    while (i < p->pos && p->buf[i] != RIG_SOF) ++i;
    if (i > 0) {
      p->skipped += i;
      drop(p, i);
    }
    if (p->pos < 2) return RIG_EV_NONE;
    vt = p->buf[1];
    len = rig_payload_len((uint8_t)(vt >> 4), (uint8_t)(vt & 0x0Fu));
    if (len < 0 || (p->pos >= 3 && p->buf[2] != (uint8_t)len)) {
      ++p->header_errors;
      drop(p, 1);
      return RIG_EV_HEADER;
    }
    need = (uint8_t)(len + (int)RIG_OVERHEAD);
    if (p->pos >= 3) p->need = need; /* VT and LEN checked */
    if (p->pos < need) return RIG_EV_NONE;
    crc = rig_crc16(p->buf + 1, (size_t)len + 3u);
    if (p->buf[need - 2] != (uint8_t)(crc >> 8) || p->buf[need - 1] != (uint8_t)(crc & 0xFFu)) {
      ++p->crc_errors;
      drop(p, 1);
      return RIG_EV_CRC;
    }
    p->frame.version = (uint8_t)(vt >> 4);
    p->frame.type = (uint8_t)(vt & 0x0Fu);
    p->frame.len = (uint8_t)len;
    p->frame.seq = p->buf[3];
    for (i = 0; i < (uint8_t)len; ++i) p->frame.payload[i] = p->buf[RIG_HEADER + i];
    ++p->frames;
    drop(p, need);
    return RIG_EV_FRAME;
  }
}

enum rig_event rig_parser_feed(struct rig_parser* p, uint8_t byte) {
  if (p->pos == 0 && byte != RIG_SOF) {
    ++p->skipped;
    return RIG_EV_NONE;
  }
  if (p->pos >= RIG_MAX_FRAME) { /* the caller did not drain with rig_parser_next() */
    ++p->skipped;
    drop(p, 1);
  }
  p->buf[p->pos++] = byte;
  if (p->pos < p->need) return RIG_EV_NONE;
  return rig_parser_next(p);
}
