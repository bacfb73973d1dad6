#include "cpu.h"

#include "run.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

namespace gfx {
namespace {

constexpr uint32_t kHeaderBytes = 16;  // opcode, size, sequence
constexpr uint32_t kDrawPacketBytes = 64;
constexpr uint32_t kClearPacketBytes = 32;

uint32_t opcode(WorkKind k) { return static_cast<uint32_t>(k) + 0x47460000u; }

}  // namespace

CpuUnit::CpuUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum, const CpuParams& p,
                 const MemoryParams& mp, BusPort& bus, Memory& memory, FrameBuffer& fb,
                 std::unique_ptr<trace::TraceReader> reader, Diagnostics& diag, WorkFifo& out)
    : TimedUnit(name, clock, quantum), p_(p), bus_(bus), master_(bus.master("cpu")), memory_(memory), fb_(fb),
      reader_(std::move(reader)), diag_(diag), out_(out), fe_(*this, diag, reader_->path(), reader_->format()) {
  ring_size_ = static_cast<uint64_t>(mp.ring_kib) * 1024;
  heap_size_ = static_cast<uint64_t>(mp.vertex_heap_kib) * 1024;
  ring_base_ = memory_.map_region("command_ring", ring_size_);
  heap_base_ = memory_.map_region("vertex_heap", heap_size_);
  SC_THREAD(run);
}

void CpuUnit::run() {
  trace::Call call;
  try {
    while (reader_->next(call)) {
      if (call.id == trace::CallId::window) report_inferred(*reader_, diag_);
      ++stats_.calls;
      work(p_.cycles_per_call);
      fe_.execute(call);
      sync_if_needed();
    }
  } catch (const trace::TraceError& e) {
    error_ = e.what();
  } catch (const std::runtime_error& e) {
    error_ = e.what();
  }
  Work end;
  end.kind = WorkKind::End;
  send(std::move(end), kHeaderBytes);
}

void CpuUnit::send(Work w, uint32_t packet_bytes) {
  // The packet, into the ring: a header the display processor will read back.
  packet_bytes = std::max(packet_bytes, kHeaderBytes);
  if (ring_pos_ + packet_bytes > ring_size_) ring_pos_ = 0;
  const uint64_t addr = ring_base_ + ring_pos_;
  uint8_t* p = memory_.data(addr);
  const uint32_t header[2] = {opcode(w.kind), packet_bytes};
  std::memcpy(p, header, 8);
  std::memcpy(p + 8, &sequence_, 8);
  ring_pos_ += packet_bytes;
  w.ring_addr = addr;
  w.packet_bytes = packet_bytes;
  ++stats_.packets;
  stats_.ring_bytes += packet_bytes;
  work(packet_bytes * p_.cycles_per_byte);
  stall_until(bus_.write(master_, MemAccess{addr, packet_bytes, 1, 0}, local_time()));
  out_.put(*this, std::move(w));  // the doorbell; waits while the ring is full
  sync_if_needed();
}

void CpuUnit::release_draw(uint64_t sequence) {
  released_ = std::max(released_, sequence);
  released_event_.notify(sc_core::SC_ZERO_TIME);
}

void CpuUnit::synced() {
  sync_pending_ = false;
  synced_event_.notify(sc_core::SC_ZERO_TIME);
}

uint64_t CpuUnit::heap_alloc(uint64_t bytes, uint64_t sequence) {
  if (bytes > heap_size_)
    throw std::runtime_error(fmt::format("a draw needs {} bytes of vertex data, more than the vertex heap "
                                         "(memory.vertex_heap_kib = {}); raise it",
                                         bytes, heap_size_ / 1024));
  uint64_t begin = heap_pos_;
  if (begin + bytes > heap_size_) begin = 0;
  const uint64_t end = begin + bytes;
  // Wait until no draw the vertex unit has not read overlaps [begin, end).
  const auto overlaps = [&] {
    for (const Live& l : live_)
      if (l.sequence > released_ && l.begin < end && begin < l.end) return true;
    return false;
  };
  if (overlaps()) {
    ++stats_.heap_waits;
    while (overlaps()) sc_core::wait(released_event_);
    resume_after_wait();
  }
  while (!live_.empty() && live_.front().sequence <= released_) live_.pop_front();
  live_.push_back({sequence, begin, end});
  heap_pos_ = end;
  return heap_base_ + begin;
}

void CpuUnit::copy_to_heap(uint64_t addr, const uint8_t* src, uint64_t bytes) {
  if (bytes == 0) return;
  std::memcpy(memory_.data(addr), src, bytes);
  work(static_cast<double>(bytes) * p_.cycles_per_byte);
  stall_until(bus_.write(master_, MemAccess{addr, static_cast<uint32_t>(bytes), 1, 0}, local_time()));
}

void CpuUnit::resize(int width, int height) {
  // The frame buffer is re-mapped only when nothing in flight uses it.
  if (fb_.layout().valid()) {
    Work s;
    s.kind = WorkKind::Sync;
    sync_pending_ = true;
    send(std::move(s), kHeaderBytes);
    while (sync_pending_) sc_core::wait(synced_event_);
    fb_.wait_displayed();
    resume_after_wait();
  }
  fb_.configure(width, height);
  Work w;
  w.kind = WorkKind::Resize;
  w.width = width;
  w.height = height;
  send(std::move(w), kHeaderBytes);
}

void CpuUnit::clear(const ClearCommand& c) {
  Work w;
  w.kind = WorkKind::Clear;
  w.clear = c;
  w.state = c.state;
  send(std::move(w), kClearPacketBytes);
}

void CpuUnit::draw(const DrawCommand& d) {
  auto dw = std::make_shared<DrawWork>();
  dw->sequence = ++sequence_;
  // Only the vertices the draw references are copied: [min, max] of its indices.
  const uint32_t lo = d.indices ? d.min_index : d.first;
  const uint32_t hi = d.indices ? d.max_index : d.first + d.count - 1;
  const uint32_t n = hi - lo + 1;
  const AttribArray* in[4] = {&d.arrays->position, &d.arrays->normal, &d.arrays->color, &d.arrays->texcoord};
  AttribArray* out[4] = {&dw->arrays.position, &dw->arrays.normal, &dw->arrays.color, &dw->arrays.texcoord};
  uint64_t bytes = 0;
  uint64_t span[4] = {0, 0, 0, 0};
  for (int k = 0; k < 4; ++k) {
    if (!in[k]->enabled) continue;
    span[k] = static_cast<uint64_t>(n - 1) * in[k]->effective_stride() + in[k]->element_bytes();
    bytes += (span[k] + 15) / 16 * 16;
  }
  const uint64_t index_bytes = d.indices ? static_cast<uint64_t>(d.count) * d.index_bytes : 0;
  uint64_t addr = heap_alloc(bytes + index_bytes, dw->sequence);
  dw->heap_begin = addr;
  dw->arrays.current = d.arrays->current;
  for (int k = 0; k < 4; ++k) {
    if (!in[k]->enabled) continue;
    *out[k] = *in[k];
    const uint8_t* src = in[k]->base + static_cast<size_t>(lo) * in[k]->effective_stride();
    copy_to_heap(addr, src, span[k]);
    out[k]->base = memory_.data(addr);
    dw->streams.push_back({addr, static_cast<uint32_t>(in[k]->element_bytes()),
                           static_cast<uint32_t>(in[k]->effective_stride())});
    stats_.vertex_bytes += span[k];
    addr += (span[k] + 15) / 16 * 16;
  }
  dw->cmd = d;
  dw->cmd.arrays = &dw->arrays;
  if (d.indices) {
    // Indices re-based on the copied range, as the hardware sees them.
    dw->indices.resize(d.count);
    for (uint32_t i = 0; i < d.count; ++i) dw->indices[i] = d.indices[i] - lo;
    dw->cmd.indices = dw->indices.data();
    dw->cmd.min_index = 0;
    dw->cmd.max_index = hi - lo;
    dw->index_addr = addr;
    std::vector<uint8_t> packed(index_bytes);
    for (uint32_t i = 0; i < d.count; ++i) std::memcpy(packed.data() + i * d.index_bytes, &dw->indices[i], d.index_bytes);
    copy_to_heap(addr, packed.data(), index_bytes);
    stats_.index_bytes += index_bytes;
    addr += index_bytes;
  } else {
    dw->cmd.first = 0;
    dw->cmd.min_index = 0;
    dw->cmd.max_index = n - 1;
  }
  dw->heap_end = addr;
  // A state change travels as its own bytes in the packet.
  uint32_t packet = kDrawPacketBytes;
  if (d.state.get() != last_state_) {
    last_state_ = d.state.get();
    packet += static_cast<uint32_t>(sizeof(RenderState));
    stats_.state_bytes += sizeof(RenderState);
  }
  Work w;
  w.kind = WorkKind::Draw;
  w.state = d.state;
  w.draw = std::move(dw);
  send(std::move(w), packet);
}

void CpuUnit::present() {
  Work w;
  w.kind = WorkKind::Present;
  w.frame = frames_++;
  if (on_present) on_present(w.frame);
  send(std::move(w), kHeaderBytes);
}

}  // namespace gfx
