// The offline model's knowledge sources: WordNet from Debian and GloVe vectors from npm.
#include <catch2/catch.hpp>

#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "lm/embeddings.hpp"
#include "lm/lexicon.hpp"
#include "lm/wordnet.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using plga::lm::Embeddings;
using plga::lm::WordNet;
namespace fs = std::filesystem;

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
  REQUIRE(wn.is_verb("drain"));
  REQUIRE(wn.is_verb("Dry"));
  REQUIRE_FALSE(wn.is_verb("tomato"));
  // how many senses, from the first, the tagged corpus saw: the sink as a fixture, never as a sump
  REQUIRE(wn.tagged("sink", WordNet::Pos::noun) == 1);
  REQUIRE(wn.senses("sink", WordNet::Pos::noun).size() == 4);
  REQUIRE(wn.tagged("coaster", WordNet::Pos::noun) == 0);
  REQUIRE(wn.tagged("no such lemma", WordNet::Pos::noun) == 0);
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
  REQUIRE_THROWS_WITH(Embeddings::load(dir / "missing.bin"), Contains("are missing"));
}

TEST_CASE("forged embeddings with a matching checksum are refused, not trusted") {
  const auto dir = plga::test::temp_dir("forged");
  const auto forge = [&](std::string bytes) {
    plga::test::write_file(dir / "e.bin", bytes);
    plga::test::write_file(dir / "e.bin.sha256", plga::sha256_hex(bytes) + "\n");
    return dir / "e.bin";
  };
  const auto header = [](std::uint32_t count, std::uint32_t dims) {
    std::string b = "PLGAEMB1";
    b.append(reinterpret_cast<const char*>(&count), 4);
    b.append(reinterpret_cast<const char*>(&dims), 4);
    return b;
  };
  REQUIRE_THROWS_WITH(Embeddings::load(forge("not an embeddings file at all")), Contains("no header"));
  REQUIRE_THROWS_WITH(Embeddings::load(forge(header(1000000, 100) + "\x03"
                                                                    "cat")),
                      Contains("word list is cut short"));
  REQUIRE_THROWS_WITH(Embeddings::load(forge(header(1, 100) +
                                             "\x03"
                                             "cat" +
                                             std::string(12, '\0'))),
                      Contains("the values do not fit 1 words of 100 numbers"));
  REQUIRE_THROWS_WITH(Embeddings::load(forge(header(1, 0) + "\x03"
                                                            "cat")),
                      Contains("0 dimensions"));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  REQUIRE_THROWS_WITH(Embeddings::load(forge(header(1, 1) +
                                             "\x03"
                                             "cat" +
                                             std::string(reinterpret_cast<const char*>(&nan), 4))),
                      Contains("not a finite number"));
  REQUIRE_THROWS_WITH(Embeddings::load(forge(header(2, 1) +
                                             "\x03"
                                             "cat\x03"
                                             "cat" +
                                             std::string(8, '\0'))),
                      Contains("'cat' is listed twice"));
}

TEST_CASE("a damaged WordNet copy is refused with how to repair it, and the lexicon's checksum is known") {
  const fs::path real = "/usr/share/wordnet";
  const auto copy = [&](const std::string& name) {
    const auto dir = plga::test::temp_dir("wordnet-" + name);
    for (const char* f : {"data.noun", "data.adj", "index.noun", "index.adj", "index.verb"})
      fs::copy_file(real / f, dir / f);
    return dir;
  };
  const auto cut_after_half = [](const fs::path& file, bool at_line_end) {
    const std::string text = plga::test::read_file(file);
    const std::size_t half = text.find('\n', text.size() / 2) + (at_line_end ? 1 : 8);
    plga::test::write_file(file, text.substr(0, half));
  };
  SECTION("a data file cut in half, mid-line or at a line's end") {
    const auto dir = copy("cut");
    cut_after_half(dir / "data.noun", false);
    REQUIRE_THROWS_WITH(WordNet::load(dir), Contains("data.noun' does not end with a complete line") &&
                                                Contains("apt-get install --reinstall wordnet-base"));
    cut_after_half(dir / "data.noun", true);
    REQUIRE_THROWS_WITH(WordNet::load(dir),
                        Contains("data.noun' is damaged: a link leads to a synset the files do not hold"));
  }
  SECTION("an index file cut at a line's end") {
    const auto dir = copy("index");
    cut_after_half(dir / "index.adj", true);
    REQUIRE_THROWS_WITH(WordNet::load(dir), Contains("index.adj' is damaged: it does not list"));
  }
  SECTION("garbage lines, or a line moved") {
    const auto dir = copy("garbage");
    std::string text = plga::test::read_file(dir / "data.adj");
    const std::size_t line = text.find('\n', text.size() / 3) + 1;
    plga::test::write_file(dir / "data.adj", text.substr(0, line) + "garbage\n" + text.substr(line));
    REQUIRE_THROWS_WITH(WordNet::load(dir),
                        Contains("data.adj' is damaged: no synset offset and word count in line 'garbage'"));
    plga::test::write_file(dir / "data.adj", text.substr(0, line) + "0" + text.substr(line));
    REQUIRE_THROWS_WITH(WordNet::load(dir), Contains("is not the line's position"));
    fs::copy_file(real / "data.adj", dir / "data.adj", fs::copy_options::overwrite_existing);
    const std::string verbs = plga::test::read_file(dir / "index.verb");
    plga::test::write_file(dir / "index.verb", verbs + "garbage\n");
    REQUIRE_THROWS_WITH(WordNet::load(dir),
                        Contains("index.verb' is damaged: a verb's lemma and part of speech 'v' are missing"));
    fs::copy_file(real / "index.verb", dir / "index.verb", fs::copy_options::overwrite_existing);
    // sink: 4 senses, 1 tagged; a tagged count above the senses is refused
    std::string nouns = plga::test::read_file(dir / "index.noun");
    const std::string sink = "\nsink n 4 5 ! @ ~ %p ; 4 ";
    const auto at = nouns.find(sink + "1 ");
    REQUIRE(at != std::string::npos);
    nouns[at + sink.size()] = '7';  // one character: g++ 12's -Wrestrict misfires on replace()
    plga::test::write_file(dir / "index.noun", nouns);
    REQUIRE_THROWS_WITH(WordNet::load(dir),
                        Contains("index.noun' is damaged: the tagged sense count is missing or exceeds the senses"));
  }
  SECTION("a missing file") {
    const auto dir = copy("missing");
    fs::remove(dir / "index.noun");
    REQUIRE_THROWS_WITH(WordNet::load(dir),
                        Contains("index.noun' is missing (install wordnet-base, or set PLGA_WORDNET)"));
  }
  REQUIRE(WordNet::standard().sha256().size() == 64);
  REQUIRE(WordNet::standard().sha256() == WordNet::load(real).sha256());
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

TEST_CASE("the lexicon reads names, stems and profiles from WordNet and GloVe alone") {
  const plga::lm::Lexicon lex(WordNet::standard(), Embeddings::standard());
  REQUIRE(lex.stem("drying") == "dry");
  REQUIRE(lex.stem("tomatoes") == "tomato");
  REQUIRE(lex.stem("heating") == "heat");
  REQUIRE(lex.stem("glass") == "glass");  // a noun in its own right: not a plural
  REQUIRE(plga::lm::head_noun("drying rack") == "rack");
  REQUIRE(plga::lm::head_noun("letter A") == "letter");
  REQUIRE(plga::lm::plural("knife") == "knives");
  REQUIRE(plga::lm::plural("box") == "boxes");

  // a knife is defined by a sharp edge; a sharp block says so in its name; a round does not
  REQUIRE(lex.bears(lex.type_profile("knife"), "sharp") >= 0.5);
  REQUIRE(lex.bears(lex.type_profile("sharp block"), "sharp") == Approx(1.0));
  REQUIRE(lex.bears(lex.type_profile("round"), "sharp") < 0.3);
  // a bowl is a container by its first sense, a box by its only one
  REQUIRE(lex.bears(lex.type_profile("bowl"), "container") >= 0.5);
  REQUIRE(lex.bears(lex.type_profile("box"), "container") >= 0.5);
  REQUIRE(lex.names("rug", "carpet"));  // a synonym is a name, not an explanation
  REQUIRE_FALSE(lex.names("rug", "fabric"));
  // a name WordNet 3.0 does not know borrows what its nearest GloVe neighbours share
  REQUIRE(lex.type_profile("iPad").count("device"));
  // ... and, among the neighbours of that kind (an iPod, an android, a PC; not a blackberry or an apple, which
  // are fruit), what most of them share: an iPad is electronic
  REQUIRE(lex.bears(lex.type_profile("iPad"), "electronic") >= 0.5);
  // a word neither source knows that names what does something is read as its verb: a drainer drains,
  // and draining is closely related to drying; a word GloVe knows is read as itself
  REQUIRE(lex.related("dry", "drainer") == Approx(lex.related("dry", "drain")));
  REQUIRE(lex.related("dry", "drainer") > 0.3);
  REQUIRE(lex.related("dry", "draineer") == 0.0);
  REQUIRE(lex.related("dry", "sinker") != Approx(lex.related("dry", "sink")));
  // qualities with an opposite, and the colour that signals one
  REQUIRE(lex.is_quality("sharp"));
  REQUIRE_FALSE(lex.is_quality("tomato"));
  REQUIRE(lex.signalled_by_colour("ripe"));
  REQUIRE_FALSE(lex.signalled_by_colour("sharp"));
  REQUIRE(lex.is_colour("green"));
  REQUIRE_FALSE(lex.is_colour("dry"));
}

TEST_CASE("a thing on a table is a physical thing or a toy shaped as a figure, read by its first reading") {
  const plga::lm::Lexicon lex(WordNet::standard(), Embeddings::standard());
  const std::string scene = "sweep the food into the sink metal knife pepper round triangle star";
  // a star is a plane figure with points, not a celestial body of hot gases
  const auto& star = lex.type_profile("star", scene);
  REQUIRE(star.count("figure"));
  REQUIRE_FALSE(star.count("hot"));
  REQUIRE(lex.is_shaped_toy("star"));
  // a triangle is a polygon before it is a drafting instrument (a kind shared with a knife's "device" is
  // too broad to pick a sense)
  REQUIRE(lex.bears(lex.type_profile("triangle", scene), "polygon") >= 0.9);
  REQUIRE(lex.bears(lex.type_profile("triangle", scene), "device") < 0.3);
  // "letter A" is the character, not a missive
  REQUIRE(lex.bears(lex.type_profile("letter A"), "alphabet") >= 0.9);
  REQUIRE(lex.bears(lex.type_profile("letter A"), "document") < 0.3);
  // a round is a thing of circular shape, not a round of ammunition
  REQUIRE(lex.bears(lex.type_profile("round"), "circular") >= 0.5);
  REQUIRE_FALSE(lex.type_profile("round").count("ammunition"));
  REQUIRE(lex.is_shaped_toy("round"));
  // what a thing is a kind of follows its first reading: a round is not a cut of beef nor "letter E"
  // vitamin E, so neither is food; a tomato is a fruit by its definition's genus
  REQUIRE_FALSE(lex.kind_of("round", {"food"}));
  REQUIRE_FALSE(lex.kind_of("letter E", {"food"}));
  REQUIRE(lex.kind_of("tomato", {"fruit"}));
  REQUIRE(lex.kind_of("apple", {"food"}));
  // having a shape does not make a thing round ("round: having a circular shape"; shape is a dimension)
  REQUIRE(lex.bears(lex.type_profile("square"), "round") < 0.3);
  REQUIRE(lex.bears(lex.type_profile("bowl"), "round") >= 0.9);
  // physical things stay physical: a saucer is a dish (its round-shape sense is a disc's first), a bowl a
  // vessel, not a concave shape
  REQUIRE_FALSE(lex.is_shaped_toy("saucer"));
  REQUIRE_FALSE(lex.is_shaped_toy("bowl"));
  REQUIRE(lex.bears(lex.type_profile("bowl"), "vessel") >= 0.9);
}
