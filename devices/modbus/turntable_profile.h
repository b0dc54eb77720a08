// A turntable profile: the register map of a Modbus RTU turntable controller (a servo drive),
// read from a versioned JSON file ("format": "northfinder-turntable-profile", "version": 1),
// so that a lab connects its own drive without writing C++. The file format is documented in
// docs/devices.md ("Writing a turntable profile"); the driver (ModbusTurntable) and the
// emulator's simulated drive (ModbusTurntableServer) both read their registers through it, and
// both encode and decode values with registerWords()/registerValue() below.
//
// Units: every numeric register converts to SI as  si = raw * scale + offset  (rate rad/s,
// acceleration rad/s^2, position rad, watchdog s). The empty path means the built-in line
// protocol (docs/protocol.md §2), which is no profile file.
#pragma once

#include <QString>
#include <QVector>

#include <optional>

namespace nf::devices {

enum class RegisterType { U16, I16, U32, I32, Float32 };
/// Which word of a 32-bit value is sent first: HighFirst is the usual Modbus order.
enum class WordOrder { HighFirst, LowFirst };
/// Holding registers (function 3 to read, 6 and 16 to write) or input registers (function 4).
enum class RegisterTable { Holding, Input };

struct RegisterSpec {
    QString name;      ///< the profile's key ("rate_setpoint"), for messages
    int address = -1;  ///< -1: the profile has no such register
    RegisterType type = RegisterType::U16;
    WordOrder wordOrder = WordOrder::HighFirst;
    RegisterTable table = RegisterTable::Holding;
    double scale = 1.0;   ///< SI per raw unit
    double offset = 0.0;  ///< SI at raw 0
    bool present() const { return address >= 0; }
    int words() const;  ///< 1 or 2
};

/// A register written with one of two raw values: enable (on/off), run (start/stop),
/// direction (positive/negative).
struct SwitchRegister {
    RegisterSpec reg;
    qint64 first = 1;   ///< on / start / positive
    qint64 second = 0;  ///< off / stop / negative
};

struct TurntableProfile {
    QString name;    ///< shown to the operator and stored with each session
    QString sha256;  ///< of the file's bytes (loadTurntableProfile); "" for a profile parsed from text
    int slaveId = 1;
    qint32 baud = 19200;
    enum class Parity { None, Even, Odd } parity = Parity::Even;
    int stopBits = 1;
    int pollPeriodMs = 100;  ///< status read while connected
    int responseTimeoutMs = 200;
    int retries = 2;  ///< resends after a timeout, before the command fails

    SwitchRegister enable;     ///< optional
    SwitchRegister run;        ///< start / stop
    SwitchRegister direction;  ///< optional: without it the rate set-point is signed
    RegisterSpec rateSetpoint;
    RegisterSpec acceleration;  ///< optional
    RegisterSpec watchdog;      ///< optional: the drive's communication watchdog
    RegisterSpec status;
    int movingBit = 0, atSpeedBit = 1, faultBit = 2;
    RegisterSpec rateFeedback;  ///< optional
    RegisterSpec position;      ///< optional: encoder angle within the turn
    RegisterSpec turns;         ///< optional: turn counter
    RegisterSpec faultCode;     ///< optional: the drive's fault code, shown with a fault

    /// Every register of the profile that is present, for reading and overlap checks.
    QVector<const RegisterSpec*> registers() const;
};

/// Parse the profile text; "" and `out`, or a message naming the field and the problem
/// ("registers.status.bits.fault: bit 16 is beyond the 16-bit status word"). `out` is left
/// unchanged on error.
[[nodiscard]] QString parseTurntableProfile(const QByteArray& json, TurntableProfile& out);
/// Read and parse a profile file; the message names the file.
[[nodiscard]] QString loadTurntableProfile(const QString& path, TurntableProfile& out);
/// SHA-256 of the profile file (hex, lower case), to store with each session; "" when unreadable.
QString turntableProfileSha256(const QString& path);

/// The raw words of `si` for the register, in wire order, or nullopt when the value does not
/// fit the register's type (an integer register rounds to the nearest count).
std::optional<QVector<quint16>> registerWords(const RegisterSpec& reg, double si);
/// The SI value of the register's words (as many as reg.words(), wire order).
double registerValue(const RegisterSpec& reg, const QVector<quint16>& words);
/// The raw integer of the register's words (switch and status registers), sign-extended for
/// signed types; a float32 register gives its value truncated.
qint64 registerRaw(const RegisterSpec& reg, const QVector<quint16>& words);
/// The words of a raw integer (switch registers): nullopt if it does not fit the type.
std::optional<QVector<quint16>> rawWords(const RegisterSpec& reg, qint64 raw);

QString registerTypeName(RegisterType type);
/// "holding register 40" / "input register 3", for messages.
QString registerPlace(const RegisterSpec& reg);

}  // namespace nf::devices
