// placeholder
#include "robot/xml_guard.h"
