#include "tandem/leader/leader.hpp"

#include "tandem/leader/angles.hpp"
#include "tandem/leader/arith.hpp"
#include "tandem/leader/flash_table.hpp"

namespace tandem {
namespace leader {

namespace {

using msg::MissionState;

// Log text, in flash. Indexed by MissionState / FailsafeCause / ResetCause values: the
// short log names are the firmware's own, tied to the schema's lists by the asserts below.
const char kStateNames[][9] TANDEM_FLASH = {"boot",    "wait",   "ready",    "trim",
                                            "takeoff", "settle", "fly",      "settled",
                                            "land",    "done",   "fs-hover", "fs-land"};
const char kCauseNames[][12] TANDEM_FLASH = {
    "", ": serial", ": nav-stale", ": emergency", ": low-batt", ": com-lost", ": reset", ": abort"};
#define TANDEM_X_RESET_NAME(name, text) text,
const char kResetNames[][10] TANDEM_FLASH = {TANDEM_LEADER_RESET_CAUSES(TANDEM_X_RESET_NAME)};
#undef TANDEM_X_RESET_NAME

// Enumerators in a list (values 0..n-1: the schema's values are distinct, see is_valid).
#define TANDEM_X_ONE(...) +1
constexpr unsigned kMissionStates = 0 TANDEM_ENUM_MissionState(TANDEM_X_ONE);
constexpr unsigned kFailsafeCauses = 0 TANDEM_ENUM_FailsafeCause(TANDEM_X_ONE);
#undef TANDEM_X_ONE
static_assert(sizeof(kStateNames) / sizeof(kStateNames[0]) == kMissionStates,
              "one log name per MissionState");
static_assert(sizeof(kCauseNames) / sizeof(kCauseNames[0]) == kFailsafeCauses,
              "one log name per FailsafeCause");
#define TANDEM_X_VALUE_BELOW(name, value, doc) \
  static_assert(value < kMissionStates, "MissionState values index kStateNames");
TANDEM_ENUM_MissionState(TANDEM_X_VALUE_BELOW)
#undef TANDEM_X_VALUE_BELOW
#define TANDEM_X_VALUE_BELOW(name, value, doc) \
  static_assert(value < kFailsafeCauses, "FailsafeCause values index kCauseNames");
    TANDEM_ENUM_FailsafeCause(TANDEM_X_VALUE_BELOW)
#undef TANDEM_X_VALUE_BELOW
        const char kTextState[] TANDEM_FLASH = "state ";
const char kTextBoot[] TANDEM_FLASH = "boot: reset ";
const char kTextParams[] TANDEM_FLASH = "params: ";
const char kTextParamsStored[] TANDEM_FLASH = "eeprom";
const char kTextParamsDefault[] TANDEM_FLASH = "defaults";

void append(msg::TextBuf& t, const char* flash) {
  for (;;) {
    const char c = flash_char(flash++);
    if (c == '\0' || t.len >= msg::kTextMax) return;
    t.chars[t.len++] = c;
  }
}

int16_t q8_to_mm16(MillimetresQ8 v) {
  return sat16(rshift(v.raw(), 8));
}

}  // namespace

void Leader::params_changed() {
  scale_ = control_scale(params_);
}

void Leader::send_payload(uint8_t id, const uint8_t* payload, uint8_t len) {
  uint8_t frame[frame::kMaxEncoded];
  const uint8_t n = len == 0 ? 0 : frame::encode(id, tx_seq_, payload, len, frame, sizeof frame);
  if (n != 0 && out_->send(frame, n)) {
    tx_seq_ = static_cast<uint8_t>(tx_seq_ + 1u);
  } else if (tx_dropped_ != 0xFFFFu) {
    ++tx_dropped_;
  }
}

void Leader::boot(ResetCause cause, uint32_t now_ms, FrameSink& out, ParamStorage& storage) {
  out_ = &out;
  storage_ = &storage;
  params_loaded_ = params_.load(storage);
  params_changed();
  mission_.boot(cause, now_ms);
  boot_text_pending_ = true;
  last_status_ms_ = last_heartbeat_ms_ = last_command_ms_ = now_ms;
  // Telemetry before the first NavState shows the parameters' figure.
  trajectory_.plan(params_, nullptr);
}

bool Leader::feed(uint8_t byte, uint32_t now_ms) {
  // The per-byte path stays small (few registers to save on the AVR): only a completed
  // frame goes on to on_frame().
  return rx_.push(byte) && on_frame(now_ms);
}

bool Leader::on_frame(uint32_t now_ms) {
  const uint8_t seq = rx_.seq();
  switch (static_cast<msg::MsgId>(rx_.id())) {
    case msg::MsgId::NavState:
      if (!rx_.decode(nav_)) return false;
      nav_pending_ = true;
      return true;
    case msg::MsgId::ParamGet: {
      msg::ParamGet m;
      if (!rx_.decode(m)) return false;
      reply_param(m.index,
                  m.index < kParamCount ? msg::ParamStatus::Ok : msg::ParamStatus::UnknownIndex);
      return false;
    }
    case msg::MsgId::ParamSet:
      if (!rx_.decode(rx_param_set_)) return false;
      reply_param(rx_param_set_.index, params_.set(rx_param_set_.index, rx_param_set_.value));
      params_changed();
      return false;
    case msg::MsgId::MissionControl: {
      msg::MissionControl m;
      if (!rx_.decode(m)) return false;
      handle_mission_control(m.action, seq, now_ms);
      return false;
    }
    case msg::MsgId::Waypoint:
      // Decoded into a member: a local would be zero-filled field by field first.
      if (!rx_.decode(rx_waypoint_)) return false;
      // The list may not change under a figure being flown: uploads on the ground only.
      send_ack(static_cast<uint8_t>(msg::MsgId::Waypoint), seq,
               mission_.on_ground_state() ? waypoints_.accept(rx_waypoint_) : msg::AckStatus::Busy);
      return false;
    default:  // valid, but nothing for the leader (e.g. the proxy's Heartbeat)
      return false;
  }
}

void Leader::control_step(uint32_t now_ms) {
  if (!nav_pending_) return;
  nav_pending_ = false;
  const uint32_t dt_us = odometry_.update(nav_);
  const MissionState before = mission_.state();
  if (before == MissionState::Fly) figure_us_ += dt_us;  // drone time, not arrival time
  const bool figure_done = figure_us_ >= trajectory_.duration_us();
  mission_.on_navstate(nav_, now_ms, figure_done, params_);
  after_transitions(before);

  // Under control (Settle, Fly, SettleEnd): the start point, the figure, the end point.
  if (mission_.command_mode() == msg::CommandMode::Move) {
    const MissionState s = mission_.state();
    setpoint_ = trajectory_.at(s == MissionState::Fly         ? figure_us_
                               : s == MissionState::SettleEnd ? trajectory_.duration_us()
                                                              : 0u);
    Estimate e;
    e.x = odometry_.x();
    e.y = odometry_.y();
    e.vx = odometry_.vx();
    e.vy = odometry_.vy();
    e.yaw = odometry_.yaw();
    e.alt = odometry_.altitude();
    control_ = control(setpoint_, e, scale_, &integral_, odometry_.dt_q16());
  } else {
    integral_ = ControlIntegral();
  }
  send_command(now_ms);
}

void Leader::after_transitions(MissionState before) {
  const MissionState s = mission_.state();
  if (s == before) return;
  if (s == MissionState::Fly && before == MissionState::Settle) figure_us_ = 0;
}

void Leader::poll(uint32_t now_ms) {
  const MissionState before = mission_.state();
  mission_.on_tick(now_ms, params_);
  after_transitions(before);
  if (mission_.auto_start_due(now_ms, params_)) start_mission(now_ms);

  // A state change sends its Command at once; otherwise repeat it while NavState is late.
  if (mission_.has_command() &&
      (mission_.state() != before ||
       now_ms - last_command_ms_ >= static_cast<uint32_t>(params_[ParamId::CommandPeriodMs]))) {
    send_command(now_ms);
  }

  if (boot_text_pending_) {
    boot_text_pending_ = false;
    send_text(msg::Severity::Info, kTextBoot,
              kResetNames[static_cast<uint8_t>(mission_.reset_cause())], kCauseNames[0]);
    send_text(params_loaded_ ? msg::Severity::Info : msg::Severity::Warning, kTextParams,
              params_loaded_ ? kTextParamsStored : kTextParamsDefault, kCauseNames[0]);
  }
  Transition t;
  if (mission_.pop_transition(&t)) {
    // "state fly", or with a failsafe cause "state fs-hover: nav-stale" (a warning).
    send_text(t.cause != msg::FailsafeCause::None ? msg::Severity::Warning : msg::Severity::Info,
              kTextState, kStateNames[static_cast<uint8_t>(t.to)],
              kCauseNames[static_cast<uint8_t>(t.cause)]);
  }
  if (due(now_ms, &last_status_ms_, ParamId::StatusPeriodMs)) send_status();
  if (due(now_ms, &last_heartbeat_ms_, ParamId::HeartbeatPeriodMs)) send_heartbeat(now_ms);
}

bool Leader::due(uint32_t now_ms, uint32_t* last_ms, ParamId period) {
  if (now_ms - *last_ms < static_cast<uint32_t>(params_[period])) return false;
  *last_ms = now_ms;
  return true;
}

void Leader::send_command(uint32_t now_ms) {
  if (!mission_.has_command()) return;
  msg::Command c;
  c.mode = mission_.command_mode();
  if (c.mode == msg::CommandMode::Move) {
    c.roll = control_.roll;
    c.pitch = control_.pitch;
    c.gaz = control_.gaz;
    c.yaw_rate = control_.yaw_rate;
  }
  send(c);
  last_command_ms_ = now_ms;
}

void Leader::send_status() {
  msg::TrajectoryStatus m;
  m.state = mission_.state();
  m.shape = trajectory_.shape();
  m.repetition = setpoint_.repetition;
  m.mission_time_ms = Milliseconds32::from_raw(figure_us_ / 1000u);
  m.setpoint_x_mm = Millimetres16::from_raw(q8_to_mm16(setpoint_.x));
  m.setpoint_y_mm = Millimetres16::from_raw(q8_to_mm16(setpoint_.y));
  m.setpoint_alt_mm = setpoint_.alt;
  m.setpoint_yaw_mrad = Milliradians16::from_raw(steps_to_mrad(setpoint_.yaw.signed_raw()));
  m.estimate_x_mm = Millimetres16::from_raw(q8_to_mm16(odometry_.x()));
  m.estimate_y_mm = Millimetres16::from_raw(q8_to_mm16(odometry_.y()));
  m.estimate_alt_mm = odometry_.altitude();
  m.estimate_yaw_mrad = Milliradians16::from_raw(steps_to_mrad(odometry_.yaw().signed_raw()));
  send(m);
}

void Leader::send_heartbeat(uint32_t now_ms) {
  msg::Heartbeat m;
  m.protocol_version = msg::kProtocolVersion;
  m.node = msg::NodeId::Leader;
  m.uptime_ms = Milliseconds32::from_raw(now_ms);
  m.failsafe = mission_.failsafe_level();
  m.failsafe_cause = mission_.failsafe_cause();
  m.rx_frames_ok = rx_.frame_stats().frames_ok;  // CRC-valid frames
  m.rx_errors = rx_.errors();
  m.tx_dropped = tx_dropped_;
  send(m);
}

void Leader::send_text(msg::Severity severity, const char* a, const char* b, const char* c) {
  msg::Text m;
  m.severity = severity;
  append(m.text, a);
  append(m.text, b);
  append(m.text, c);
  send(m);
}

void Leader::send_ack(uint8_t id, uint8_t seq, msg::AckStatus status) {
  msg::Ack a;
  a.acked_id = id;
  a.acked_seq = seq;
  a.status = status;
  send(a);
}

void Leader::reply_param(uint8_t index, msg::ParamStatus status) {
  msg::ParamValue v;
  v.index = index;
  v.value = params_.get(index);
  v.status = status;
  v.count = kParamCount;
  v.table_crc = kParamTableCrc;
  send(v);
}

msg::AckStatus Leader::start_mission(uint32_t now_ms) {
  // The Ack says why a start is refused: Rejected (not ready, no waypoint list) or
  // OutOfRange (the figure's parameters do not make a flyable figure).
  if (!mission_.can_start(now_ms, params_)) return msg::AckStatus::Rejected;
  const PlanResult r = trajectory_.plan(params_, &waypoints_);
  if (r != PlanResult::Ok)
    return r == PlanResult::NoWaypoints ? msg::AckStatus::Rejected : msg::AckStatus::OutOfRange;
  odometry_.reset();  // the world frame: here, facing the current heading
  integral_ = ControlIntegral();
  figure_us_ = 0;
  return mission_.start(now_ms, params_);
}

void Leader::handle_mission_control(msg::MissionAction action, uint8_t seq, uint32_t now_ms) {
  msg::AckStatus status = msg::AckStatus::Ok;
  switch (action) {
    case msg::MissionAction::Start:
      status = start_mission(now_ms);
      break;
    case msg::MissionAction::Abort:
      status = mission_.abort(now_ms);
      break;
    case msg::MissionAction::SaveParams:
    case msg::MissionAction::ResetParams:
      // EEPROM writes block for milliseconds per byte: only on the ground.
      if (!mission_.on_ground_state()) {
        status = msg::AckStatus::Rejected;
        break;
      }
      if (action == msg::MissionAction::ResetParams) {
        params_.set_defaults();
        params_changed();
      }
      params_.save(*storage_);
      break;
  }
  send_ack(static_cast<uint8_t>(msg::MsgId::MissionControl), seq, status);
}

}  // namespace leader
}  // namespace tandem
