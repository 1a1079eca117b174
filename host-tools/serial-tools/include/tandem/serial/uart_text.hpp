// A UART byte stream made fit for a terminal (`tandem avr-run` on the leader firmware, whose
// UART0 carries protocol frames between lines of text): text passes through byte for byte,
// a 0x00-delimited frame with a good CRC becomes one line ("[frame seq 3] NavState ..."),
// and any other run of non-text bytes one line of hex, so no raw binary reaches the screen.
#pragma once

#include <string>

namespace tandem::serial {

enum class FrameView { Decoded, Hex };

// Text is 0x20..0x7E, tab, CR and LF; a stream of only text comes back unchanged.
std::string uart_text(const std::string& bytes, FrameView view = FrameView::Decoded);

}  // namespace tandem::serial
