#pragma once
// Keeps a simulated suit on virtualcan (sim:PORT) off any bus it did not start
// (docs/architecture.md, "Isolation"). Qt's virtualcan makes the first device on
// a port its server and lets every later one join, so a port another program
// serves would mix two suits' frames. Two sessions racing for one port are kept
// apart by a name only one process can hold (an abstract Unix socket: no file,
// released when the process ends); any other program is detected by the port.

#include <QLocalServer>
#include <QString>
#include <memory>

namespace sare::runtime {

class VirtualCanPortClaim {
public:
    // True and held until release() when the port is free; false with *error naming why.
    bool claim(int port, QString *error);
    void release() { m_claim.reset(); }

private:
    std::unique_ptr<QLocalServer> m_claim;
};

} // namespace sare::runtime
