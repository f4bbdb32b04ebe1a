/* pneuma rig firmware for the Arduino Mega2560 (ATmega2560, 16 MHz), protocol version 2
 * (docs/RIG_PROTOCOL.md).
 *
 *   USART0, 1 Mbaud 8N1 (U2X, UBRR = 1: exact) <- STATES | DUTY | CONFIG frames
 *                                               -> one STATUS frame per valid command
 *   PORTA (Arduino pins 22..29): valve k on PA<k>, order [m1 in, m1 out, ..., m4 out]
 *   ADC0..ADC7 (Arduino A0..A7): F/T gauge voltages and the angle sensors;
 *   ADC8..ADC11 (Arduino A8..A11, PK0..PK3, MUX5 in ADCSRB): the pressure transducers of
 *     muscles m1..m4. The 12 channels are sampled round-robin, AVCC reference, prescaler
 *     64 (250 kHz ADC clock): 13 ADC clocks = 52 us a conversion (56 us with the
 *     interrupt), every channel about every 0.67 ms, inside the 1 ms tick (prescaler
 *     128 would need 1.25 ms). No command is answered before the first full sweep.
 *   Timer1, 10 kHz: software PWM (inlets open from the start of the period, exhausts
 *     up to its end, like valve_pwm.pwm on the host) and the command watchdog.
 *
 * The command watchdog vents the valves (inlets closed, exhausts open) when no valid
 * STATES or DUTY command has arrived for watchdog_ms (default 50 ms); the next valid
 * command resumes. At reset the valves are vented. The AVR's own watchdog (120 ms)
 * resets the MCU if the main loop stops; a reset leaves the pins high-impedance
 * (the valve drivers' pull-downs close every valve) until the firmware runs again. */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>
#include <stdint.h>
#include <util/atomic.h>

#include "rig_protocol.h"

#define RX_RING 256u /* power of two; holds a burst of 36 commands (after a host or USB stall) */

static volatile uint8_t rx_ring[RX_RING];
static volatile uint8_t rx_head, rx_tail;
static volatile uint16_t rx_overruns; /* ring full or USART data overrun / framing error */

static volatile uint16_t adc_value[RIG_ADC_CHANNELS];
static uint8_t adc_channel;
static volatile uint8_t adc_swept; /* every channel converted once since reset */

/* shared with the timer ISR; written by the main loop with interrupts off */
static volatile uint8_t mode_duty;      /* 0: states, 1: software PWM */
static volatile uint8_t states;         /* valve bits in states mode */
static volatile uint16_t on_pending[RIG_VALVES]; /* PWM on-time in timer ticks, next period */
static volatile uint8_t pending_new;
static volatile uint16_t period_ticks = RIG_PWM_PERIOD_DEFAULT;
/* round(d * period / 255) = (d * duty_scale + 2^19) >> 20 for every d and period of the
 * protocol (checked exhaustively), with no division on the command path */
static uint32_t duty_scale = ((uint32_t)RIG_PWM_PERIOD_DEFAULT * (1UL << 20) + 127UL) / 255UL;
static volatile uint16_t watchdog_ms = RIG_WATCHDOG_DEFAULT_MS;
static volatile uint16_t since_cmd_ms = 0xFFFFu;
static volatile uint8_t vented = 1;
static volatile uint16_t watchdog_trips;

/* Valve k's edge in the running period, in timer ticks: an inlet (even k) is open while
 * pwm_count < edge[k], an exhaust (odd k) while pwm_count >= edge[k] (the period minus
 * its on-time). Timer ISR, and CONFIG with interrupts off. */
static uint16_t edge[RIG_VALVES];
static uint16_t pwm_count;
static uint8_t sub_ms;
static uint8_t next_out = RIG_VENT_MASK; /* written at the ISR's entry: edges without jitter */

ISR(USART0_RX_vect) {
  const uint8_t status = UCSR0A;
  const uint8_t b = UDR0;
  const uint8_t next = (uint8_t)((rx_head + 1u) & (RX_RING - 1u));
  if (status & ((1 << DOR0) | (1 << FE0))) ++rx_overruns;
  if (next == rx_tail) {
    ++rx_overruns;
    return;
  }
  rx_ring[rx_head] = b;
  rx_head = next;
}

/* Single conversions, the next channel chosen before the next start (a MUX change
 * during a conversion would only take effect after it). Channels 8..15 are MUX5 = 1
 * with MUX4:0 = channel - 8. */
#define ADC_PRESCALER_BITS ((1 << ADPS2) | (1 << ADPS1)) /* 64 */

ISR(ADC_vect) {
  adc_value[adc_channel] = ADC;
  if (++adc_channel == RIG_ADC_CHANNELS) {
    adc_channel = 0;
    adc_swept = 1;
  }
  ADCSRB = adc_channel >= 8u ? (uint8_t)(1 << MUX5) : 0u;
  ADMUX = (uint8_t)((1 << REFS0) | (adc_channel & 7u));
  ADCSRA |= (1 << ADSC);
}

ISR(TIMER1_COMPA_vect) {
  uint8_t out = 0, k;
  PORTA = next_out;
  if (++sub_ms == 10u) {
    sub_ms = 0;
    if (since_cmd_ms != 0xFFFFu) ++since_cmd_ms;
  }
  if (!vented && since_cmd_ms > watchdog_ms) { /* > : at least watchdog_ms have passed */
    vented = 1;
    ++watchdog_trips;
  }
  if (vented) {
    out = RIG_VENT_MASK;
  } else if (mode_duty) {
    uint16_t c = pwm_count;
    if (c == 0 && pending_new) {
      const uint16_t n = period_ticks;
      for (k = 0; k < RIG_VALVES; k += 2) {
        edge[k] = on_pending[k];
        edge[k + 1] = (uint16_t)(n - on_pending[k + 1]);
      }
      pending_new = 0;
    }
    /* constant masks, unrolled: this runs at 10 kHz beside a 1 Mbaud receiver */
    if (c < edge[0]) out |= 0x01u;
    if (c >= edge[1]) out |= 0x02u;
    if (c < edge[2]) out |= 0x04u;
    if (c >= edge[3]) out |= 0x08u;
    if (c < edge[4]) out |= 0x10u;
    if (c >= edge[5]) out |= 0x20u;
    if (c < edge[6]) out |= 0x40u;
    if (c >= edge[7]) out |= 0x80u;
  } else {
    out = states;
  }
  if (++pwm_count >= period_ticks) pwm_count = 0;
  next_out = out;
}

static void uart_put(uint8_t b) {
  while (!(UCSR0A & (1 << UDRE0))) {
  }
  UDR0 = b;
}

static struct rig_parser parser;
static struct rig_status st;
static uint8_t have_seq, last_seq;

/* Streams the status frame: the CRC of each byte is computed while the previous one is
 * on the wire, so the first byte leaves as soon as the payload is packed. */
static void send_status(uint8_t seq, uint8_t extra_flags) {
  uint8_t payload[RIG_LEN_STATUS];
  uint8_t k, len, head[RIG_HEADER];
  uint16_t crc = 0xFFFFu;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    for (k = 0; k < RIG_ADC_CHANNELS; ++k) st.adc[k] = adc_value[k];
    st.watchdog_trips = watchdog_trips;
    st.frame_errors = (uint16_t)(parser.header_errors + rx_overruns);
    st.valves = PORTA;
    st.flags = (uint8_t)((st.flags & RIG_F_RESET) | (vented ? RIG_F_VENTED : 0) | (mode_duty ? RIG_F_DUTY : 0) |
                         extra_flags);
  }
  st.crc_errors = (uint16_t)parser.crc_errors;
  head[0] = RIG_SOF;
  head[1] = (uint8_t)((RIG_VERSION << 4) | RIG_T_STATUS);
  head[2] = RIG_LEN_STATUS;
  head[3] = seq;
  uart_put(head[0]);
  for (k = 1; k < RIG_HEADER; ++k) {
    uart_put(head[k]);
    crc = rig_crc16_update(crc, head[k]);
  }
  len = rig_pack_status(payload, &st); /* RIG_LEN_STATUS: st.version is RIG_VERSION */
  for (k = 0; k < len; ++k) {
    uart_put(payload[k]);
    crc = rig_crc16_update(crc, payload[k]);
  }
  uart_put((uint8_t)(crc >> 8));
  uart_put((uint8_t)(crc & 0xFFu));
  st.flags &= (uint8_t)~RIG_F_RESET;
}

static void on_frame(const struct rig_frame* f) {
  uint8_t k, extra = 0;
  struct rig_config cfg;
  if (f->type == RIG_T_STATUS) { /* wrong direction */
    ++parser.header_errors;
    return;
  }
  if (have_seq && f->seq != (uint8_t)(last_seq + 1u)) ++st.seq_gaps;
  have_seq = 1;
  last_seq = f->seq;
  if (f->type == RIG_T_STATES) {
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
      states = f->payload[0];
      PORTA = next_out = states; /* at once, so that the status reports the applied state */
      mode_duty = 0;
      since_cmd_ms = 0;
      vented = 0;
    }
  } else if (f->type == RIG_T_DUTY) {
    uint16_t on[RIG_VALVES];
    for (k = 0; k < RIG_VALVES; ++k) /* >> 16 is byte moves on the AVR, a shift by 20 a loop */
      on[k] = (uint16_t)((uint16_t)((f->payload[k] * duty_scale + (1UL << 19)) >> 16) >> 4);
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
      for (k = 0; k < RIG_VALVES; ++k) on_pending[k] = on[k];
      pending_new = 1;
      if (!mode_duty || vented) pwm_count = 0; /* a fresh period starts with these duties */
      mode_duty = 1;
      since_cmd_ms = 0;
      vented = 0;
    }
  } else if (f->type == RIG_T_CONFIG) {
    rig_decode_config(f, &cfg);
    if (cfg.pwm_period_100us < RIG_PWM_PERIOD_MIN || cfg.pwm_period_100us > RIG_PWM_PERIOD_MAX ||
        cfg.watchdog_ms < RIG_WATCHDOG_MIN_MS || cfg.watchdog_ms > RIG_WATCHDOG_MAX_MS) {
      extra = RIG_F_BAD_CONFIG;
    } else {
      ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
        period_ticks = cfg.pwm_period_100us;
        duty_scale = ((uint32_t)cfg.pwm_period_100us * (1UL << 20) + 127UL) / 255UL;
        watchdog_ms = cfg.watchdog_ms;
        pwm_count = 0;
        for (k = 0; k < RIG_VALVES; ++k) {
          on_pending[k] = 0;
          edge[k] = (k & 1u) ? period_ticks : 0u; /* every valve shut until the next DUTY */
        }
      }
      extra = RIG_F_CONFIG;
    }
  }
  ++st.commands_ok;
  send_status(f->seq, extra);
}

int main(void) {
  MCUSR = 0;
  wdt_disable();
  PORTA = RIG_VENT_MASK;
  DDRA = 0xFF;

  UCSR0A = (1 << U2X0);
  UBRR0 = (uint16_t)(F_CPU / (8UL * 1000000UL) - 1UL);
  UCSR0C = (1 << UCSZ01) | (1 << UCSZ00);
  UCSR0B = (1 << RXEN0) | (1 << TXEN0) | (1 << RXCIE0);

  TCCR1A = 0;
  OCR1A = (uint16_t)(F_CPU / 8UL / 10000UL - 1UL);
  TCCR1B = (1 << WGM12) | (1 << CS11); /* CTC, prescaler 8 */
  TIMSK1 = (1 << OCIE1A);

  ADMUX = (1 << REFS0);
  ADCSRB = 0;
  DIDR0 = 0xFF; /* no digital input buffers on the analog pins in use */
  DIDR2 = 0x0F;
  ADCSRA = (1 << ADEN) | (1 << ADIE) | ADC_PRESCALER_BITS;

  rig_parser_init(&parser);
  st.version = RIG_VERSION;
  st.flags = RIG_F_RESET;
  wdt_enable(WDTO_120MS);
  sei();
  ADCSRA |= (1 << ADSC);
  /* No status reports a channel before its first conversion (about 0.7 ms; the receive
   * interrupt queues what arrives meanwhile). */
  while (!adc_swept) wdt_reset();

  for (;;) {
    wdt_reset();
    while (rx_tail != rx_head) {
      const uint8_t b = rx_ring[rx_tail];
      enum rig_event e;
      rx_tail = (uint8_t)((rx_tail + 1u) & (RX_RING - 1u));
      for (e = rig_parser_feed(&parser, b); e != RIG_EV_NONE; e = rig_parser_next(&parser))
        if (e == RIG_EV_FRAME) on_frame(&parser.frame);
    }
  }
}
