#pragma once

#include <QLoggingCategory>

// "imulab.vibration": info and above by default; QT_LOGGING_RULES="imulab.vibration.debug=true" for more.
Q_DECLARE_LOGGING_CATEGORY(lcVibration)
