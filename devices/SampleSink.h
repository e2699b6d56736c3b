#pragma once
// Synchronous hook for whoever must react to each frame without an event-loop hop (the
// assist controller). SuitLink calls it ON THE LINK THREAD right after a frame is decoded,
// before any signal is emitted; the sink may call SuitLink::sendCommand() from inside, which
// writes the frame at once on that thread. Keep the calls short: they sit on the receive path.

#include "devices/FrameCodec.h"
#include "devices/SuitMessages.h"

namespace sare::devices {

class SampleSink {
public:
    virtual ~SampleSink() = default;
    virtual void onSksSample(const control::SksSample &sample) = 0;
    virtual void onActuatorStatus(const control::ActuatorStatus &status) = 0;
    virtual void onEStop(const EStop &) {}
    virtual void onCommand(const ReceivedCommand &) {} // a node-side sink (the simulated actuator)
    virtual void onHeartbeat(const HostHeartbeat &) {} // likewise
    virtual void onFrameRejected(RejectReason, const QString &) {} // CRC/counter/range faults
    virtual void onNodeOnlineChanged(NodeId, bool) {}
    // Every frame read (before decoding) or written, for the raw frame log.
    virtual void onRawFrame(const QCanBusFrame &, bool /*transmitted*/, control::TimeUs /*wallUs*/) {}
};

} // namespace sare::devices
