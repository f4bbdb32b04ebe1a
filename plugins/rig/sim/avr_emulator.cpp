// simavr glue for AvrEmulator (see the header).
#include "sim/avr_emulator.hpp"

#include <cstdlib>
#include <stdexcept>

extern "C" {
#include <avr_adc.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_irq.h>
}

namespace pneuma::rig {

struct AvrEmulator::Sim {
  avr_t* avr = nullptr;
  avr_irq_t* uart_in = nullptr;
  avr_irq_t* adc[8] = {};
};

AvrEmulator::AvrEmulator(const std::string& elf_path) : sim_(std::make_unique<Sim>()) {
  elf_firmware_t fw{};
  if (elf_read_firmware(elf_path.c_str(), &fw) != 0)
    throw std::runtime_error("simavr: cannot read the firmware ELF '" + elf_path + "'");
  sim_->avr = avr_make_mcu_by_name("atmega2560");
  if (sim_->avr == nullptr) throw std::runtime_error("simavr: this libsimavr has no atmega2560 core");
  avr_t* avr = sim_->avr;
  avr_init(avr);
  avr_load_firmware(avr, &fw);
  avr->frequency = kFrequencyHz;
  avr->vcc = avr->avcc = avr->aref = 5000;
  avr->log = 0;

  std::uint32_t flags = 0;  // no stdio echo of the UART, no host sleeps while it polls
  avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
  avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);

  sim_->uart_in = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), &on_uart_out, this);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON), &on_xon, this);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF), &on_xoff, this);
  avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('A'), IOPORT_IRQ_PIN_ALL), &on_porta, this);
  for (int ch = 0; ch < 8; ++ch) sim_->adc[ch] = avr_io_getirq(avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC0 + ch);
  if (sim_->uart_in == nullptr || sim_->adc[0] == nullptr) throw std::runtime_error("simavr: USART0 or ADC not found");
}

AvrEmulator::~AvrEmulator() {
  if (sim_->avr != nullptr) {
    avr_terminate(sim_->avr);
    free(sim_->avr);
  }
}

void AvrEmulator::run_cycles(std::uint64_t n) {
  avr_t* avr = sim_->avr;
  const std::uint64_t end = avr->cycle + n;
  while (avr->cycle < end) {
    const int state = avr_run(avr);
    if (state == cpu_Done || state == cpu_Crashed)
      throw std::runtime_error("simavr: the firmware stopped (crashed or returned from main)");
  }
}

std::uint64_t AvrEmulator::cycle() const { return sim_->avr->cycle; }

void AvrEmulator::send(std::span<const std::uint8_t> bytes) {
  pending_.insert(pending_.end(), bytes.begin(), bytes.end());
  flush_input();
}

void AvrEmulator::flush_input() {
  while (!xoff_ && !pending_.empty()) {
    const std::uint8_t b = pending_.front();
    pending_.pop_front();
    last_input_cycle_ = sim_->avr->cycle;
    avr_raise_irq(sim_->uart_in, b);
  }
}

std::vector<AvrEmulator::TxByte> AvrEmulator::take_output() {
  std::vector<TxByte> v;
  v.swap(out_);
  return v;
}

std::vector<AvrEmulator::Edge> AvrEmulator::take_edges() {
  std::vector<Edge> v;
  v.swap(edges_);
  return v;
}

void AvrEmulator::set_adc_mv(int ch, std::uint32_t mv) {
  if (ch >= 0 && ch < 8) avr_raise_irq(sim_->adc[ch], mv);
}

void AvrEmulator::on_uart_out(avr_irq_t*, std::uint32_t value, void* self) {
  auto* e = static_cast<AvrEmulator*>(self);
  e->out_.push_back({e->sim_->avr->cycle, static_cast<std::uint8_t>(value)});
}

void AvrEmulator::on_xon(avr_irq_t*, std::uint32_t, void* self) {
  auto* e = static_cast<AvrEmulator*>(self);
  e->xoff_ = false;
  e->flush_input();
}

void AvrEmulator::on_xoff(avr_irq_t*, std::uint32_t, void* self) { static_cast<AvrEmulator*>(self)->xoff_ = true; }

void AvrEmulator::on_porta(avr_irq_t*, std::uint32_t value, void* self) {
  auto* e = static_cast<AvrEmulator*>(self);
  const auto v = static_cast<std::uint8_t>(value);
  if (e->porta_seen_ && v == e->porta_) return;
  e->porta_seen_ = true;
  e->porta_ = v;
  e->edges_.push_back({e->sim_->avr->cycle, v});
}

}  // namespace pneuma::rig
