// The one message schema shared by the leader firmware, the drone proxies, the
// follower and the host tools. Every message, field, enum and flag is defined exactly
// once, in the X-macro lists below; the structs, the little-endian codecs, the size
// constants and the documentation tables (messages_meta.hpp, docs/protocol.md) are
// all generated from these lists. Units and scales come from each field's type
// (units.hpp), so they cannot drift from the code.
//
// To add a field or message: edit the list, bump kProtocolVersion if an existing
// layout changes, run `tandem protocol doc --write docs/protocol.md`.
#pragma once

#include <stdint.h>

#include "tandem/units.hpp"
#include "tandem/wire.hpp"

namespace tandem {
namespace msg {

// Bumped whenever the layout or meaning of an existing message changes.
constexpr uint8_t kProtocolVersion = 1;

// Longest Text line, in bytes (not NUL-terminated on the wire).
constexpr uint8_t kTextMax = 40;

// ---- enumerations: X(enumerator, value, description) --------------------------------------------

#define TANDEM_ENUM_NodeId(X)               \
  X(Unknown, 0, "not set")                  \
  X(Proxy, 1, "drone-proxy on an AR.Drone") \
  X(Leader, 2, "leader AVR firmware")       \
  X(Follower, 3, "follower computer")       \
  X(Host, 4, "host tool: tandem CLI or simulation")

#define TANDEM_ENUM_CommandMode(X)                                                                \
  X(Hover, 0, "hold position with the drone's own vision hover (AT*PCMD flag 0); values ignored") \
  X(Move, 1, "fly with roll/pitch/gaz/yaw_rate (AT*PCMD flag 1)")                                 \
  X(TakeOff, 2, "take off, then keep flying (AT*REF bit 9 set); values ignored")                  \
  X(Land, 3, "land (AT*REF without bit 9); values ignored")                                       \
  X(Emergency, 4, "cut the motors now (AT*REF emergency bit until the drone reports emergency)")  \
  X(FlatTrim, 5, "calibrate level on the ground (AT*FTRIM); refused while flying")                \
  X(ResetEmergency, 6, "clear the drone's emergency state (AT*REF emergency bit while it shows)")

#define TANDEM_ENUM_CtrlState(X)              \
  X(Default, 0, "navdata ctrl_state major 0") \
  X(Init, 1, "initialising")                  \
  X(Landed, 2, "on the ground")               \
  X(Flying, 3, "flying under PCMD control")   \
  X(Hovering, 4, "hovering")                  \
  X(Test, 5, "test mode")                     \
  X(TakingOff, 6, "take-off transition")      \
  X(GotoFix, 7, "goto-fix transition")        \
  X(Landing, 8, "landing transition")         \
  X(Looping, 9, "flip/looping transition")

#define TANDEM_ENUM_FailsafeLevel(X)           \
  X(None, 0, "normal operation")               \
  X(Hover, 1, "input lost or stale: hovering") \
  X(Land, 2, "input lost for long, or drone fault: landing")

#define TANDEM_ENUM_FailsafeCause(X)                                              \
  X(None, 0, "no failsafe")                                                       \
  X(SerialSilence, 1, "no valid frame on the serial link")                        \
  X(NavdataStale, 2, "no navdata from the drone")                                 \
  X(DroneEmergency, 3, "the drone reports emergency")                             \
  X(LowBattery, 4, "the drone reports low battery")                               \
  X(ComLost, 5, "the drone lost its command link")                                \
  X(ResetInFlight, 6, "controller restarted (watchdog/brown-out) while airborne") \
  X(Commanded, 7, "an explicit abort command")

#define TANDEM_ENUM_ParamStatus(X)                        \
  X(Ok, 0, "read or written")                             \
  X(UnknownIndex, 1, "no parameter with this index")      \
  X(OutOfRange, 2, "value outside the parameter's range") \
  X(ReadOnly, 3, "parameter cannot be written now")       \
  X(StorageError, 4, "persistent storage failed")

#define TANDEM_ENUM_MissionState(X)                                    \
  X(Boot, 0, "starting up")                                            \
  X(WaitLink, 1, "waiting for NavState from the proxy")                \
  X(Ready, 2, "link up, on the ground, waiting for the start trigger") \
  X(FlatTrim, 3, "sending flat trim")                                  \
  X(TakeOff, 4, "taking off")                                          \
  X(Settle, 5, "hovering at the start point before the figure")        \
  X(Fly, 6, "flying the trajectory")                                   \
  X(SettleEnd, 7, "hovering at the end point after the figure")        \
  X(Land, 8, "landing")                                                \
  X(Done, 9, "landed after a mission")                                 \
  X(FailsafeHover, 10, "failsafe: hovering (NavState stale)")          \
  X(FailsafeLand, 11, "failsafe: landing")

#define TANDEM_ENUM_TrajectoryShape(X)                      \
  X(Hover, 0, "hold a point")                               \
  X(Line, 1, "back and forth along the leader's y axis")    \
  X(Circle, 2, "circle with the pattern facing the centre") \
  X(FigureEight, 3, "lemniscate of Gerono")                 \
  X(Waypoints, 4, "uploaded waypoint list")

#define TANDEM_ENUM_Severity(X) \
  X(Debug, 0, "debug")          \
  X(Info, 1, "information")     \
  X(Warning, 2, "warning")      \
  X(Error, 3, "error")

#define TANDEM_ENUM_MissionAction(X)                                     \
  X(Start, 0, "start the configured mission (on the ground, link up)")   \
  X(Abort, 1, "stop the mission: hover, then land")                      \
  X(SaveParams, 2, "write the current parameters to persistent storage") \
  X(ResetParams, 3, "restore compiled defaults (RAM and storage)")

#define TANDEM_ENUM_AckStatus(X)                     \
  X(Ok, 0, "accepted")                               \
  X(Rejected, 1, "not allowed in the current state") \
  X(OutOfRange, 2, "a value is out of range")        \
  X(Busy, 3, "try again later")

// All enumerations: E(Name, description).
#define TANDEM_ENUMS(E)                                  \
  E(NodeId, "who sent a Heartbeat")                      \
  E(CommandMode, "what a Command asks the drone to do")  \
  E(CtrlState, "AR.Drone control state (navdata major)") \
  E(FailsafeLevel, "failsafe reaction in force")         \
  E(FailsafeCause, "why a failsafe is in force")         \
  E(ParamStatus, "result of a parameter access")         \
  E(MissionState, "leader mission state machine")        \
  E(TrajectoryShape, "leader trajectory shape")          \
  E(Severity, "Text severity")                           \
  E(MissionAction, "MissionControl action")              \
  E(AckStatus, "Ack result")

// ---- bit sets: X(flag, bit, description)
// ----------------------------------------------------------

#define TANDEM_BITS_NavFlags(X)                                                   \
  X(Flying, 0, "drone reports flying (navdata state bit 0)")                      \
  X(Emergency, 1, "drone in emergency, motors off (state bit 31)")                \
  X(LowBattery, 2, "battery too low (state bit 15)")                              \
  X(ComWatchdog, 3, "drone's 50 ms command watchdog fired (state bit 30)")        \
  X(ComLost, 4, "drone lost its command link (state bit 13)")                     \
  X(MotorsProblem, 5, "motor fault (state bit 12)")                               \
  X(AnglesOutOfRange, 6, "attitude out of range (state bit 19)")                  \
  X(Cutout, 7, "motor cut-out detected (state bit 22)")                           \
  X(UltrasoundDeaf, 8, "altitude sensor deaf (state bit 21)")                     \
  X(TooMuchWind, 9, "too much wind (state bit 20)")                               \
  X(SoftwareFault, 10, "software fault, land as soon as possible (state bit 14)") \
  X(TimeFromProxy, 11, "no navdata time option: drone_time_us is the proxy's clock")

#define TANDEM_BITSETS(B) B(NavFlags, uint16_t, "NavState flags")

// ---- messages: M(Name, id, description); fields: F(type, name, description)
// ------------------------ Frames: sender-side sequence numbers; all multi-byte fields
// little-endian. Frames and conventions: body frame x forward, y right, z down (FRD); angles in the
// drone's convention, yaw clockwise-positive seen from above.

#define TANDEM_MESSAGES(M)                                                              \
  M(Heartbeat, 1, "liveness and link health, every node, both directions, 1 Hz")        \
  M(NavState, 2, "drone state, proxy -> controller, every navdata packet up to 100 Hz") \
  M(Command, 3, "flight command, controller -> proxy, 50 Hz or on every NavState")      \
  M(ParamGet, 4, "read a parameter by index, host -> node")                             \
  M(ParamSet, 5, "write a parameter by index, host -> node")                            \
  M(ParamValue, 6, "a parameter's value, node -> host, answer to ParamGet/ParamSet")    \
  M(TrajectoryStatus, 7, "leader telemetry, 10 Hz")                                     \
  M(Text, 8, "short log line")                                                          \
  M(MissionControl, 9, "mission action, host -> leader")                                \
  M(Waypoint, 10, "one waypoint of an uploaded list, host -> leader")                   \
  M(Ack, 11, "acknowledges MissionControl and Waypoint")

#define TANDEM_FIELDS_Heartbeat(F)                                       \
  F(uint8_t, protocol_version, "sender's kProtocolVersion")              \
  F(NodeId, node, "sender")                                              \
  F(Milliseconds32, uptime_ms, "time since the sender started")          \
  F(FailsafeLevel, failsafe, "failsafe reaction in force at the sender") \
  F(FailsafeCause, failsafe_cause, "why")                                \
  F(uint16_t, rx_frames_ok, "frames received and accepted (wraps)")      \
  F(uint16_t, rx_errors, "frames rejected, all causes (wraps)")          \
  F(uint16_t, tx_dropped, "outgoing frames dropped because the link was busy (wraps)")

#define TANDEM_FIELDS_NavState(F)                                                            \
  F(Microseconds32, drone_time_us, "drone clock, unwrapped by the proxy (wraps at 2^32 us)") \
  F(uint16_t, navdata_seq, "low 16 bits of the navdata sequence number")                     \
  F(NavFlags, flags, "drone state flags")                                                    \
  F(CtrlState, ctrl_state, "control state (navdata ctrl_state major)")                       \
  F(uint8_t, ctrl_minor, "navdata ctrl_state minor")                                         \
  F(Percent8, battery_pct, "battery charge")                                                 \
  F(Milliradians16, roll_mrad, "roll phi, positive right side down")                         \
  F(Milliradians16, pitch_mrad, "pitch theta, positive nose up")                             \
  F(Milliradians16, yaw_mrad, "yaw psi in [-pi, pi), positive clockwise seen from above")    \
  F(Millimetres16, altitude_mm, "height above ground")                                       \
  F(MmPerS16, vx_mm_s, "body x (forward) velocity from the drone's visual odometry")         \
  F(MmPerS16, vy_mm_s, "body y (right) velocity from the drone's visual odometry")           \
  F(MmPerS16, vz_mm_s, "body z (down) velocity; many firmwares report 0")

#define TANDEM_FIELDS_Command(F)                                                               \
  F(CommandMode, mode, "what to do")                                                           \
  F(CmdFraction, roll, "of control:euler_angle_max; positive tilts right, accelerates right")  \
  F(CmdFraction, pitch, "of control:euler_angle_max; positive nose up, accelerates backwards") \
  F(CmdFraction, gaz, "of control:control_vz_max; positive climbs")                            \
  F(CmdFraction, yaw_rate, "of control:control_yaw; positive turns clockwise from above")

#define TANDEM_FIELDS_ParamGet(F) F(uint8_t, index, "parameter index, 0..count-1")

#define TANDEM_FIELDS_ParamSet(F)                  \
  F(uint8_t, index, "parameter index, 0..count-1") \
  F(int32_t, value, "new value in the parameter's unit (see the node's parameter table)")

#define TANDEM_FIELDS_ParamValue(F)                          \
  F(uint8_t, index, "parameter index")                       \
  F(int32_t, value, "current value in the parameter's unit") \
  F(ParamStatus, status, "result of the request")            \
  F(uint8_t, count, "number of parameters on the node")      \
  F(uint16_t, table_crc, "CRC-16 of the node's parameter table (names, units, ranges)")

#define TANDEM_FIELDS_TrajectoryStatus(F)                                         \
  F(MissionState, state, "mission state")                                         \
  F(TrajectoryShape, shape, "figure being flown")                                 \
  F(uint8_t, repetition, "current lap or pass, from 0")                           \
  F(Milliseconds32, mission_time_ms, "time since the figure started")             \
  F(Millimetres16, setpoint_x_mm, "setpoint, world x (leader's initial forward)") \
  F(Millimetres16, setpoint_y_mm, "setpoint, world y (leader's initial right)")   \
  F(Millimetres16, setpoint_alt_mm, "setpoint height")                            \
  F(Milliradians16, setpoint_yaw_mrad, "setpoint yaw, clockwise-positive")        \
  F(Millimetres16, estimate_x_mm, "odometry estimate, world x")                   \
  F(Millimetres16, estimate_y_mm, "odometry estimate, world y")                   \
  F(Millimetres16, estimate_alt_mm, "measured height")                            \
  F(Milliradians16, estimate_yaw_mrad, "measured yaw (unwrapped, then wrapped to pi)")

#define TANDEM_FIELDS_Text(F)         \
  F(Severity, severity, "importance") \
  F(TextBuf, text, "ASCII, up to kTextMax bytes, fills the rest of the payload")

#define TANDEM_FIELDS_MissionControl(F) F(MissionAction, action, "what to do")

#define TANDEM_FIELDS_Waypoint(F)                                   \
  F(uint8_t, index, "position in the list, from 0")                 \
  F(uint8_t, count, "length of the list being uploaded")            \
  F(Millimetres16, x_mm, "world x")                                 \
  F(Millimetres16, y_mm, "world y")                                 \
  F(Millimetres16, alt_mm, "height")                                \
  F(Milliradians16, yaw_mrad, "yaw on arrival, clockwise-positive") \
  F(MmPerS16, speed_mm_s, "cruise speed towards this waypoint")     \
  F(Milliseconds16, hold_ms, "time to hold on arrival")

#define TANDEM_FIELDS_Ack(F)                                        \
  F(uint8_t, acked_id, "message id being acknowledged")             \
  F(uint8_t, acked_seq, "frame sequence number being acknowledged") \
  F(AckStatus, status, "result")

// ---- generated declarations
// ----------------------------------------------------------------------

#define TANDEM_X_ENUMERATOR(name, value, doc) name = value,
#define TANDEM_X_ENUM_CASE(name, value, doc) \
  case value:                                \
    return true;
#define TANDEM_X_DECLARE_ENUM(Name, doc)                                        \
  enum class Name : uint8_t { TANDEM_ENUM_##Name(TANDEM_X_ENUMERATOR) };        \
  inline bool is_valid(Name v) {                                                \
    switch (static_cast<uint8_t>(v)) { TANDEM_ENUM_##Name(TANDEM_X_ENUM_CASE) } \
    return false;                                                               \
  }
TANDEM_ENUMS(TANDEM_X_DECLARE_ENUM)
#undef TANDEM_X_DECLARE_ENUM
#undef TANDEM_X_ENUM_CASE
#undef TANDEM_X_ENUMERATOR

#define TANDEM_X_BIT_CONST(name, bit, doc) \
  static constexpr Rep k##name = static_cast<Rep>(1u << bit);
#define TANDEM_X_BIT_MASK(name, bit, doc) | (1u << bit)
#define TANDEM_X_DECLARE_BITSET(Name, RepT, doc)                                                  \
  struct Name {                                                                                   \
    using Rep = RepT;                                                                             \
    TANDEM_BITS_##Name(TANDEM_X_BIT_CONST) static constexpr Rep kDefined =                        \
        static_cast<Rep>(0u TANDEM_BITS_##Name(TANDEM_X_BIT_MASK));                               \
    Rep bits = 0;                                                                                 \
    constexpr bool has(Rep mask) const { return (bits & mask) != 0; }                             \
    void set(Rep mask, bool on) { bits = static_cast<Rep>(on ? (bits | mask) : (bits & ~mask)); } \
    constexpr bool operator==(Name o) const { return bits == o.bits; }                            \
  };
TANDEM_BITSETS(TANDEM_X_DECLARE_BITSET)
#undef TANDEM_X_DECLARE_BITSET
#undef TANDEM_X_BIT_MASK
#undef TANDEM_X_BIT_CONST

// Text payload: the bytes of one line, length implied by the frame.
struct TextBuf {
  uint8_t len = 0;
  char chars[kTextMax] = {};
  // Copies up to kTextMax bytes of a NUL-terminated string.
  void assign(const char* s) {
    len = 0;
    while (s[len] != '\0' && len < kTextMax) {
      chars[len] = s[len];
      ++len;
    }
  }
};

#define TANDEM_X_MSG_ID(Name, id, doc) Name = id,
enum class MsgId : uint8_t { TANDEM_MESSAGES(TANDEM_X_MSG_ID) };
#undef TANDEM_X_MSG_ID

#define TANDEM_X_FIELD(T, name, doc) T name = T();
#define TANDEM_X_DECLARE_MSG(Name, id, doc)   \
  struct Name {                               \
    static constexpr MsgId kId = MsgId::Name; \
    TANDEM_FIELDS_##Name(TANDEM_X_FIELD)      \
  };
TANDEM_MESSAGES(TANDEM_X_DECLARE_MSG)
#undef TANDEM_X_DECLARE_MSG
#undef TANDEM_X_FIELD

}  // namespace msg

// ---- wire traits of the schema's own types
// --------------------------------------------------------
namespace wire {

#define TANDEM_X_ENUM_WIRE(Name, doc)                                            \
  template <>                                                                    \
  struct WireTraits<msg::Name> {                                                 \
    static constexpr uint8_t kSize = 1;                                          \
    static void put(Writer& w, msg::Name v) { w.byte(static_cast<uint8_t>(v)); } \
    static bool get(Reader& r, msg::Name& v) {                                   \
      v = static_cast<msg::Name>(r.byte());                                      \
      return msg::is_valid(v);                                                   \
    }                                                                            \
  };
TANDEM_ENUMS(TANDEM_X_ENUM_WIRE)
#undef TANDEM_X_ENUM_WIRE

// Undefined flag bits must be zero: a frame with one set is rejected.
#define TANDEM_X_BITSET_WIRE(Name, RepT, doc)                             \
  template <>                                                             \
  struct WireTraits<msg::Name> {                                          \
    static constexpr uint8_t kSize = sizeof(RepT);                        \
    static void put(Writer& w, msg::Name v) { put_int<RepT>(w, v.bits); } \
    static bool get(Reader& r, msg::Name& v) {                            \
      v.bits = get_int<RepT>(r);                                          \
      return (v.bits & static_cast<RepT>(~msg::Name::kDefined)) == 0;     \
    }                                                                     \
  };
TANDEM_BITSETS(TANDEM_X_BITSET_WIRE)
#undef TANDEM_X_BITSET_WIRE

// Variable length: occupies whatever remains of the payload (so it must be last).
template <>
struct WireTraits<msg::TextBuf> {
  static constexpr uint8_t kSize = 0;  // minimum
  static constexpr uint8_t kMaxSize = msg::kTextMax;
  static void put(Writer& w, const msg::TextBuf& v) {
    const uint8_t n = v.len < msg::kTextMax ? v.len : msg::kTextMax;
    for (uint8_t i = 0; i < n; ++i)
      w.byte(static_cast<uint8_t>(v.chars[i]));
  }
  static bool get(Reader& r, msg::TextBuf& v) {
    const uint8_t n = r.remaining();
    if (n > msg::kTextMax) return false;
    v.len = n;
    for (uint8_t i = 0; i < msg::kTextMax; ++i) {
      if (i >= n) break;
      v.chars[i] = static_cast<char>(r.byte());
    }
    return true;
  }
};

template <typename T>
struct MaxSize {
  static constexpr uint8_t value = WireTraits<T>::kSize;
};
template <>
struct MaxSize<msg::TextBuf> {
  static constexpr uint8_t value = WireTraits<msg::TextBuf>::kMaxSize;
};

}  // namespace wire

namespace msg {

// Payload sizes and codecs of each message, generated from the field lists.
template <typename M>
struct MsgTraits;

#define TANDEM_X_MIN_SIZE(T, name, doc) +wire::WireTraits<T>::kSize
#define TANDEM_X_MAX_SIZE(T, name, doc) +wire::MaxSize<T>::value
#define TANDEM_X_PUT(T, name, doc) wire::put(w, m.name);
#define TANDEM_X_GET(T, name, doc) ok = wire::get(r, m.name) && ok;
#define TANDEM_X_MSG_CODEC(Name, id, doc)                                                 \
  template <>                                                                             \
  struct MsgTraits<Name> {                                                                \
    static constexpr uint8_t kMinSize = 0 TANDEM_FIELDS_##Name(TANDEM_X_MIN_SIZE);        \
    static constexpr uint8_t kMaxSize = 0 TANDEM_FIELDS_##Name(TANDEM_X_MAX_SIZE);        \
  };                                                                                      \
  /* Writes the payload; returns its size, or 0 if `cap` is too small. */                 \
  inline uint8_t encode_payload(const Name& m, uint8_t* out, uint8_t cap) {               \
    wire::Writer w(out, cap);                                                             \
    TANDEM_FIELDS_##Name(TANDEM_X_PUT) return w.ok() ? w.size() : 0;                      \
  }                                                                                       \
  /* Reads a payload; false on a wrong length or a value the schema forbids. */           \
  inline bool decode_payload(const uint8_t* in, uint8_t len, Name& m) {                   \
    if (len < MsgTraits<Name>::kMinSize || len > MsgTraits<Name>::kMaxSize) return false; \
    wire::Reader r(in, len);                                                              \
    bool ok = true;                                                                       \
    TANDEM_FIELDS_##Name(TANDEM_X_GET) return ok && r.ok() && r.remaining() == 0;         \
  }
TANDEM_MESSAGES(TANDEM_X_MSG_CODEC)
#undef TANDEM_X_MSG_CODEC
#undef TANDEM_X_GET
#undef TANDEM_X_PUT
#undef TANDEM_X_MAX_SIZE
#undef TANDEM_X_MIN_SIZE

// The largest payload of any message.
#define TANDEM_X_MAXOF(Name, id, doc) \
  (MsgTraits<Name>::kMaxSize > m ? MsgTraits<Name>::kMaxSize : m),
constexpr uint8_t max_payload_size() {
  uint8_t m = 0;
  const uint8_t sizes[] = {TANDEM_MESSAGES(TANDEM_X_MAXOF) 0};
  for (uint8_t s : sizes)
    m = s > m ? s : m;
  return m;
}
#undef TANDEM_X_MAXOF

// Whether `id` names a message of this protocol version.
inline bool is_known(uint8_t id) {
#define TANDEM_X_KNOWN(Name, nid, doc) \
  case nid:                            \
    return true;
  switch (id) { TANDEM_MESSAGES(TANDEM_X_KNOWN) }
#undef TANDEM_X_KNOWN
  return false;
}

// Decodes a payload of message `id` and hands the message to `handler(const Msg&)`.
// Returns false for an unknown id or an invalid payload. Every message type is
// instantiated: firmware that handles a few types may switch on the id itself.
template <typename Handler>
bool dispatch(uint8_t id, const uint8_t* payload, uint8_t len, Handler& handler) {
  switch (id) {
#define TANDEM_X_DISPATCH(Name, nid, doc)               \
  case nid: {                                           \
    Name m;                                             \
    if (!decode_payload(payload, len, m)) return false; \
    handler(m);                                         \
    return true;                                        \
  }
    TANDEM_MESSAGES(TANDEM_X_DISPATCH)
#undef TANDEM_X_DISPATCH
    default:
      return false;
  }
}

}  // namespace msg
}  // namespace tandem
