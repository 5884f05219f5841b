#include "common/transport/dds/intraprocess.h"

#include <fastrtps/xmlparser/XMLProfileManager.h>

namespace skyweave::dds {

namespace {
using XmlProfiles = eprosima::fastrtps::xmlparser::XMLProfileManager;

void set_delivery(eprosima::fastrtps::IntraprocessDeliveryType type) {
  auto settings = XmlProfiles::library_settings();
  settings.intraprocess_delivery = type;
  XmlProfiles::library_settings(settings);
}
}  // namespace

ScopedIntraprocessOff::ScopedIntraprocessOff()
    : saved_(static_cast<int>(XmlProfiles::library_settings().intraprocess_delivery)) {
  set_delivery(eprosima::fastrtps::INTRAPROCESS_OFF);
}

ScopedIntraprocessOff::~ScopedIntraprocessOff() {
  set_delivery(static_cast<eprosima::fastrtps::IntraprocessDeliveryType>(saved_));
}

}  // namespace skyweave::dds
