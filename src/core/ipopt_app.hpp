#pragma once
// What every Ipopt solve of the project shares:
//  * one process-wide lock: Ipopt 3.11 with Debian's sequential MUMPS keeps
//    global solver state, and two solves at once crash
//    (bench/ipopt_thread_probe.cpp); every TNLP solve takes it;
//  * one set of options (quiet, tol 1e-11, at most 500 iterations, adaptive mu).
#include <IpIpoptApplication.hpp>
#include <mutex>

namespace momav::core {
std::mutex& ipopt_mutex();
// A quiet, configured application; `linear_constraints` tells Ipopt that the
// constraint Jacobian is constant. Call with ipopt_mutex() held.
Ipopt::SmartPtr<Ipopt::IpoptApplication> make_ipopt_app(bool linear_constraints);
}  // namespace momav::core
