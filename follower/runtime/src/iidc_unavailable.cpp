// make_dc1394_api() of a follower built without libdc1394 (the static board build): the
// IidcSource then says how to get IIDC. Programs that link tandem_follower_dc1394 get
// the real one (iidc_dc1394.cpp) and this file is not linked in.
#include "tandem/follower/runtime/iidc_source.hpp"

namespace tandem::follower::runtime {

std::unique_ptr<IidcApi> make_dc1394_api() {
  return nullptr;
}

}  // namespace tandem::follower::runtime
