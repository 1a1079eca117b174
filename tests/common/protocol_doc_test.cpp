// docs/protocol.md must carry exactly the tables generated from the schema in code.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "tandem/protocol/protocol_doc.hpp"

TEST_CASE("docs/protocol.md agrees with the message schema", "[messages][docs]") {
  const std::string path = std::string(TANDEM_SOURCE_DIR) + "/docs/protocol.md";
  std::ifstream in(path);
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc_tables = tandem::protocol::extract_generated_section(ss.str());
  const std::string code_tables = tandem::protocol::render_protocol_tables();
  INFO("docs/protocol.md is out of date: run `tandem protocol doc --write docs/protocol.md`");
  CHECK(doc_tables == code_tables);
}
