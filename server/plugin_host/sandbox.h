// The worker's sandbox, applied by trajbench-plugin-worker in two stages.
//
// ApplyWorkerLimits, before the plugin library is loaded: RLIMIT_AS (bytes), RLIMIT_CPU soft limit
// ceil(seconds) (SIGXCPU; the budget for loading and creating the plugin; the host raises the soft
// limit before every scene, worker_process.h), RLIMIT_CORE 0. The hard CPU limit is left as
// inherited, because an unprivileged host could never raise it again once lowered.
//
// ApplyFileLimit, after the plugin is created: RLIMIT_NOFILE = the fds open now + 64, so that the
// plugin's own files stay open and a shared-memory fd received by SCM_RIGHTS always fits.
//
// InstallSeccompFilter, after the plugin is created and described: PR_SET_NO_NEW_PRIVS, then a
// filter loaded with SCMP_FLTATR_CTL_TSYNC (threads the plugin started in create are filtered too;
// a failure to synchronise them fails the load, which is fatal for the worker) and a foreign
// syscall ABI killing the process (SCMP_FLTATR_ACT_BADARCH).
//
// The filter is a DENY LIST on an allow-by-default base, on purpose: plugins include ML runtimes
// (thread pools, JIT compilers, GPU drivers, memory allocators) whose syscall set is wide and
// changes between versions, so an allow list would break real models. What is denied (EPERM
// unless said otherwise):
// - network and processes: socket, socketpair, connect, bind, listen, accept, accept4, execve,
//   execveat, fork, vfork, clone without CLONE_THREAD (threads stay possible); clone3, whose flags
//   the filter cannot read, fails with ENOSYS so that the C library falls back to clone;
// - other processes (the host above all): ptrace, process_vm_readv, process_vm_writev,
//   process_madvise, pidfd_open, pidfd_getfd, pidfd_send_signal, tkill, kcmp, perf_event_open, bpf,
//   userfaultfd; kill, tgkill, rt_sigqueueinfo and rt_tgsigqueueinfo unless their first argument is
//   the worker's own pid (abort() signals itself); prlimit64 unless its pid is 0 (itself);
// - namespaces and mounts: unshare, setns, mount, umount2, pivot_root, fsopen, fsconfig, fsmount,
//   fspick, move_mount, open_tree, mount_setattr;
// - io_uring_setup, io_uring_enter, io_uring_register (their operations bypass this filter);
// - writing files: open and openat with O_WRONLY, O_RDWR, O_CREAT or O_TRUNC, creat, openat2 (its
//   flags cannot be read: ENOSYS, so that libraries fall back to openat), unlink, unlinkat, rename,
//   renameat, renameat2, mkdir, mkdirat, rmdir, mknod, mknodat, truncate, ftruncate, chmod, fchmod,
//   fchmodat, fchmodat2 (by its number on x86-64 and AArch64 where libseccomp does not know it),
//   chown, fchown, lchown, fchownat, link, linkat, symlink, symlinkat, utime, utimes, futimesat,
//   utimensat, setxattr, lsetxattr, fsetxattr, removexattr, lremovexattr, fremovexattr, and
//   setxattrat, removexattrat, file_setattr where libseccomp knows them (names it does not know are
//   skipped).
// Reading files, memory management, the already-open socket, signals to itself and threads work.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_SANDBOX_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_SANDBOX_H_

#include <cstdint>

#include "absl/status/status.h"

namespace trajbench::plugin_host {

absl::Status ApplyWorkerLimits(int64_t address_space_bytes, double cpu_seconds);

absl::Status ApplyFileLimit();

absl::Status InstallSeccompFilter();

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_SANDBOX_H_
