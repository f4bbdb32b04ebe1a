/* The rig's serial protocol, versions 1 and 2 (docs/RIG_PROTOCOL.md documents every byte).
 * Plain C99, no allocation, no libc beyond <stdint.h>/<stddef.h>: compiled by avr-gcc
 * for the Mega2560 firmware and by the host compilers for the rig plugin and tests.
 *
 * Frame:  SOF | VT | LEN | SEQ | payload[LEN] | CRC_HI | CRC_LO
 *   SOF   0xA5
 *   VT    protocol version (high nibble) | frame type (low nibble)
 *   LEN   payload length; each (version, type) has exactly one valid length
 *   SEQ   sequence number (a command's SEQ is echoed by the status answering it)
 *   CRC   CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) over VT..payload, big-endian
 * Multi-byte payload fields are big-endian.
 *
 * Versions. The version nibble names the layout of that one frame. Version 2 appended
 * the four muscle pressure transducers (ADC8..ADC11) to STATUS and changed nothing else:
 * STATES, DUTY and CONFIG have one layout in both, and rig_encode() writes every frame
 * with the oldest version that has its layout (commands as version 1), so firmware of
 * either version takes the host's commands. Receivers accept every version from
 * RIG_VERSION_MIN to RIG_VERSION, each with its own length; a newer version is refused
 * (a header error), never misread. */
#ifndef PNEUMA_RIG_PROTOCOL_H
#define PNEUMA_RIG_PROTOCOL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define RIG_SOF 0xA5u
#define RIG_VERSION 2u     /* the newest layout: the STATUS this firmware sends */
#define RIG_VERSION_MIN 1u /* the oldest layout still decoded */
#define RIG_HEADER 4u  /* SOF, VT, LEN, SEQ */
#define RIG_OVERHEAD 6u /* header + CRC */

enum rig_type {
  RIG_T_STATES = 0x1, /* host -> fw: 8 on/off valve states, payload 1 byte (bit k = valve k) */
  RIG_T_DUTY = 0x2,   /* host -> fw: 8 duties 0..255, firmware software PWM */
  RIG_T_CONFIG = 0x3, /* host -> fw: PWM period (100 us units), watchdog (ms) */
  RIG_T_STATUS = 0x8  /* fw -> host: answer to every valid command */
};

#define RIG_LEN_STATES 1u
#define RIG_LEN_DUTY 8u
#define RIG_LEN_CONFIG 4u
#define RIG_LEN_STATUS 36u    /* version 2 */
#define RIG_LEN_STATUS_V1 28u /* version 1: no pressures */
#define RIG_MAX_PAYLOAD 36u
#define RIG_MAX_FRAME (RIG_MAX_PAYLOAD + RIG_OVERHEAD)
#define RIG_ADC_CHANNELS 12u   /* ADC0..ADC11 in a version-2 status */
#define RIG_ADC_CHANNELS_V1 8u /* ADC0..ADC7 in a version-1 status */
#define RIG_PRESSURES 4u       /* transducers of muscles m1..m4 ... */
#define RIG_ADC_PRESSURE 8u    /* ... on ADC8..ADC11 (Arduino A8..A11, PK0..PK3) */
#define RIG_VALVES 8u

/* status flags */
#define RIG_F_VENTED 0x01u   /* the watchdog vented the valves; cleared by the next valid command */
#define RIG_F_DUTY 0x02u     /* the last command was a duty command (firmware PWM running) */
#define RIG_F_RESET 0x04u    /* first status after a firmware reset */
#define RIG_F_CONFIG 0x08u   /* this status answers a CONFIG frame that was applied */
#define RIG_F_BAD_CONFIG 0x10u /* this status answers a CONFIG frame that was out of range */

/* CONFIG ranges (values outside are refused with RIG_F_BAD_CONFIG) */
#define RIG_PWM_PERIOD_MIN 10u   /* 1 ms, in 100 us units */
#define RIG_PWM_PERIOD_MAX 1000u /* 100 ms */
#define RIG_PWM_PERIOD_DEFAULT 400u /* 40 ms (25 Hz) */
#define RIG_WATCHDOG_MIN_MS 2u
#define RIG_WATCHDOG_MAX_MS 1000u
#define RIG_WATCHDOG_DEFAULT_MS 50u

/* Valve k in the order of plant.wrist / valve_pwm.pwm: [m1 in, m1 out, ..., m4 out].
 * Vent (the safe state): inlets closed, exhausts open. */
#define RIG_VENT_MASK 0xAAu

struct rig_frame {
  uint8_t version; /* RIG_VERSION_MIN..RIG_VERSION */
  uint8_t type;
  uint8_t seq;
  uint8_t len;
  uint8_t payload[RIG_MAX_PAYLOAD];
};

struct rig_status {
  uint8_t version; /* layout: 2 carries adc[8..11]; 1 does not (they decode as 0) */
  uint8_t flags;
  uint8_t valves;            /* valve pin states when the status was built, bit k = valve k */
  uint16_t commands_ok;      /* valid commands received (wraps) */
  uint16_t crc_errors;       /* frames whose CRC did not match (wraps) */
  uint16_t frame_errors;     /* bad version/type/length, receive overruns (wraps) */
  uint16_t watchdog_trips;   /* times the watchdog vented the valves (wraps) */
  uint16_t seq_gaps;         /* commands whose SEQ was not the previous SEQ + 1 (wraps) */
  uint16_t adc[RIG_ADC_CHANNELS]; /* 10-bit ADC0..ADC11, 0..1023 for 0..AREF (AVCC) */
};

struct rig_config {
  uint16_t pwm_period_100us;
  uint16_t watchdog_ms;
};

/* CRC-16/CCITT-FALSE; check value of "123456789" is 0x29B1. */
uint16_t rig_crc16(const uint8_t* data, size_t n);
uint16_t rig_crc16_update(uint16_t crc, uint8_t byte);

/* The one valid payload length of a type in a version, or -1 for an unknown version or
 * type. */
int rig_payload_len(uint8_t version, uint8_t type);
/* The oldest version in which type has payload length len, or 0 when none has. */
uint8_t rig_layout_version(uint8_t type, uint8_t len);

/* Writes a frame into out (capacity cap), version rig_layout_version(type, len); returns
 * its length, or 0 when no version has that type and length or cap is too small. */
size_t rig_encode(uint8_t* out, size_t cap, uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t len);

size_t rig_encode_states(uint8_t* out, size_t cap, uint8_t seq, uint8_t valve_bits);
size_t rig_encode_duty(uint8_t* out, size_t cap, uint8_t seq, const uint8_t duty[RIG_VALVES]);
size_t rig_encode_config(uint8_t* out, size_t cap, uint8_t seq, const struct rig_config* cfg);
/* In the layout of st->version (1 or 2); 0 for another version. */
size_t rig_encode_status(uint8_t* out, size_t cap, uint8_t seq, const struct rig_status* st);

/* The STATUS payload alone in the layout of st->version, for senders that stream the
 * frame; returns its length (RIG_LEN_STATUS_V1 or RIG_LEN_STATUS), 0 for another version. */
uint8_t rig_pack_status(uint8_t payload[RIG_LEN_STATUS], const struct rig_status* st);

/* Payload decoders; return 0 on success, -1 when the frame is not of that type (or, for
 * a status, not of a known version's length). A version-1 status sets adc[8..11] = 0. */
int rig_decode_status(const struct rig_frame* f, struct rig_status* st);
int rig_decode_config(const struct rig_frame* f, struct rig_config* cfg);

/* Incremental receiver: feed bytes one by one. */
enum rig_event {
  RIG_EV_NONE = 0,   /* need more bytes */
  RIG_EV_FRAME = 1,  /* a valid frame is in parser->frame */
  RIG_EV_CRC = 2,    /* a frame with a valid header failed its CRC */
  RIG_EV_HEADER = 3  /* a SOF was followed by a bad version, type or length */
};

struct rig_parser {
  uint8_t buf[RIG_MAX_FRAME];
  uint8_t pos;  /* bytes held in buf (buf[0] is a SOF when pos > 0) */
  uint8_t need; /* length of the frame in buf once its header is checked, else 0: the
                   bytes before it only need storing (the AVR parses at 1 Mbaud) */
  struct rig_frame frame;
  uint32_t frames, crc_errors, header_errors, skipped; /* skipped: bytes outside frames */
};

void rig_parser_init(struct rig_parser* p);
/* Appends a byte and returns the first event it causes. After an error the parser
 * rescans the bytes it held for the next SOF (one corrupted frame costs at most that
 * frame), which can yield further events: call rig_parser_next() until RIG_EV_NONE
 * before feeding the next byte:
 *   for (e = rig_parser_feed(p, b); e != RIG_EV_NONE; e = rig_parser_next(p)) ... */
enum rig_event rig_parser_feed(struct rig_parser* p, uint8_t byte);
enum rig_event rig_parser_next(struct rig_parser* p);

#ifdef __cplusplus
}
#endif

#endif
