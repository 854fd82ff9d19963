// Checks that run before any XML parsing and refuse input that would block, crash or hang the XML parser.
#pragma once

#include <cstddef>
#include <string>

namespace robot {

/// Reads a whole robot file of at most `max_bytes` bytes. The path is checked with stat() before it is opened,
/// so a FIFO or device is refused without ever blocking on it.
/// @throws ModelError "PATH: message" if the path does not exist or cannot be opened, is a directory, is not a
/// regular file, or is larger than `max_bytes` (the message gives the size and the limit).
std::string readRobotFile(const std::string& path, std::size_t max_bytes);

/// Scans XML text in one linear pass, tokenising it the way TinyXML does (comments, CDATA sections,
/// declarations and processing instructions, <!DOCTYPE ...> and other <!...> markup, quoted attribute values,
/// character references, self-closing tags), and refuses what TinyXML's recursive parser would overflow its
/// stack on or could read past the end of the text with.
/// @throws ModelError "SOURCE:LINE: XML elements nested deeper than N levels" when an element sits more than
/// `max_depth` levels deep (the root element is level 1), and "SOURCE:LINE: XML error: ..." for a NUL byte,
/// a truncated or malformed UTF-8 sequence, an unterminated comment, CDATA section, declaration or tag,
/// a malformed tag or character reference, an '&' that starts no entity, an XML declaration after the file's
/// start, or an element with more than 1000 attributes.
void checkXmlNesting(const std::string& text, const std::string& source, int max_depth);

}  // namespace robot
