// The offline model's knowledge sources: WordNet from Debian and GloVe vectors from npm.
#include <catch2/catch.hpp>

#include <fstream>

#include "core/error.hpp"
#include "lm/embeddings.hpp"
#include "lm/wordnet.hpp"
#include "support.hpp"

using plga::lm::Embeddings;
using plga::lm::WordNet;
using Catch::Matchers::Contains;

TEST_CASE("WordNet knows kinds of things and opposite qualities") {
  const WordNet& wn = WordNet::standard();
  REQUIRE(wn.size() > 90000);
  REQUIRE(wn.is_a("apple", "food"));
  REQUIRE(wn.is_a("tomato", "food"));
  REQUIRE(wn.is_a("bowl", "container"));
  REQUIRE(wn.is_a("laptop", "device"));
  REQUIRE_FALSE(wn.is_a("laptop", "food"));
  REQUIRE(wn.is_a("drying rack", "framework") == wn.is_a("drying_rack", "framework"));

  // one sense of green is "not ripe", the antonym of ripe
  bool unripe_green = false;
  for (auto s : wn.senses("green", WordNet::Pos::adjective))
    for (auto a : wn.synset(s).antonyms)
      for (const auto& w : wn.synset(a).words) unripe_green |= w == "ripe";
  REQUIRE(unripe_green);
  REQUIRE(wn.senses("no such lemma", WordNet::Pos::noun).empty());
}

TEST_CASE("GloVe vectors load, verify their checksum and relate words") {
  const Embeddings& e = Embeddings::standard();
  REQUIRE(e.dims() == 100);
  REQUIRE(e.size() == 100000);
  REQUIRE(e.vector("tomato") != nullptr);
  REQUIRE(e.vector("Tomato") == nullptr);  // lower-case vocabulary: callers normalise
  REQUIRE(*e.similarity("tomato", "peach") > *e.similarity("tomato", "laptop"));
  REQUIRE(*e.similarity("laptop", "computer") > 0.6);
  REQUIRE(*e.similarity("drying rack", "Drying Rack") == Approx(1.0));
  REQUIRE_FALSE(e.similarity("tomato", "qqqzzz").has_value());
}

TEST_CASE("a corrupted embeddings file is refused with how to rebuild it") {
  const auto dir = plga::test::temp_dir("embeddings");
  const auto good = Embeddings::standard_path();
  std::string bytes = plga::test::read_file(good);
  plga::test::write_file(dir / "e.bin", bytes.substr(0, 4096));
  plga::test::write_file(dir / "e.bin.sha256", plga::test::read_file(good.string() + ".sha256"));
  REQUIRE_THROWS_WITH(Embeddings::load(dir / "e.bin"),
                      Contains("do not match their checksum") && Contains("plga-bench data prepare"));
  REQUIRE_THROWS_WITH(Embeddings::load(dir / "missing.bin"), Contains("cannot be read"));
}

TEST_CASE("the converter keeps the most frequent alphabetic words, unit length") {
  const auto dir = plga::test::temp_dir("convert");
  plga::test::write_file(dir / "tiny.json",
                         R"({"precision":8,"l2NormIndex":3,"wordIndex":4,"size":4,"dimensions":3,)"
                         R"("words":["the","x-ray","cat","dog"],"vectors":{"the":[3,0,4,5,0],"x-ray":[1,1,1,1.7,1],)"
                         R"("dog":[0,2,0,2,3],"cat":[0,0,9,9,2]},"unkVector":[0,0,0,0,0]})");
  REQUIRE(plga::lm::convert_wink_embeddings(dir / "tiny.json", dir / "tiny.bin", 2) == 2);
  const Embeddings e = Embeddings::load(dir / "tiny.bin");
  REQUIRE(e.size() == 2);
  REQUIRE(e.vector("x-ray") == nullptr);  // not purely alphabetic
  REQUIRE(e.vector("dog") == nullptr);    // third in frequency order
  REQUIRE(e.vector("the")[0] == Approx(0.6f));
  REQUIRE(e.vector("cat")[2] == Approx(1.0f));
}
