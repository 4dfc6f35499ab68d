// A TCP port for a run's rendezvous on one machine.
#pragma once

namespace shr {

// A port on 127.0.0.1 that no one listens on now (the kernel's choice for port 0); another
// process may take it before the caller binds it. Throws std::runtime_error when there is none.
int free_loopback_port();

}  // namespace shr
