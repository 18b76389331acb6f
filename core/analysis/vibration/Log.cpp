#include "analysis/vibration/Log.h"

Q_LOGGING_CATEGORY(lcVibration, "imulab.vibration", QtInfoMsg)
