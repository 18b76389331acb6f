#pragma once

namespace imulab::platform {

/// Qt's GUI platforms (offscreen too) want XDG_RUNTIME_DIR; a session without one (a service, a
/// container, `sudo`) gets a private one, as Qt would make it: $TMPDIR/imulab-runtime-UID, used
/// only when it is this user's and mode 0700 (made so when new). Nothing is set otherwise, and Qt
/// then says why itself.
void ensureRuntimeDir();

} // namespace imulab::platform
