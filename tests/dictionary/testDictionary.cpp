// Tests for the OpenFOAM-style dictionary reader (sph::Dictionary).
#include "../support/ErrorOf.hpp"
#include "../support/ScratchDir.hpp"
#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"
#include "sph/dictionary/Tokenizer.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using sph::Dictionary;
using sph::InputError;
using Catch::Matchers::Contains;

namespace {

using sph::testsupport::TempDir;

using sph::testsupport::errorOf;

const char* const controlDict = R"(/*--------------------------------*- C++ -*----------------------------------*\
  comment block
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      controlDict;
}
// line comment
application     liquidSph;
startFrom       latestTime;
endTime         1.5;
deltaT          1e-4;
adjustTimeStep  yes;
gravity         (0 -9.81 0);
name            "a quoted string";
probes          ((0 0.1) (0.5 0.2 ));   // nested lists
functions
{
    front { type surgeFront; writeInterval 0.01; }
}
depth           0.4;
halfDepth       $depth;
other           $functions/front/type;
)";

}  // namespace

// ------------------------------------------------------------------ reading

TEST_CASE("FoamFile header is parsed but hidden from keys()", "[dictionary]") {
    const Dictionary d = Dictionary::fromString(controlDict, "system/controlDict");
    const std::vector<std::string> expected{"application", "startFrom", "endTime", "deltaT", "adjustTimeStep",
                                            "gravity",     "name",      "probes",  "functions", "depth",
                                            "halfDepth",   "other"};
    CHECK(d.keys() == expected);
    CHECK(d.found("FoamFile"));
    CHECK(d.subDict("FoamFile").get<std::string>("class") == "dictionary");
    CHECK(d.subDict("FoamFile").get<double>("version") == 2.0);
    CHECK(d.name() == "controlDict");
    CHECK(d.fileName() == "system/controlDict");
    CHECK(d.line() == 1);
    CHECK(d.lineOf("application") == 12);
    CHECK(d.lineOf("functions") == 20);
}

TEST_CASE("scalars, words, switches and strings", "[dictionary]") {
    const Dictionary d = Dictionary::fromString(R"(
        a 1.5; b 1e-4; c -3; d 42; e +7; f 2e3;
        kernel Wendland.C2; field p_rgh; scheme div(phi,U);
        on1 yes; on2 on; on3 true; off1 no; off2 off; off3 false;
        s "a \"quoted\" string // not a comment";
        path "C:\\temp";
    )");
    CHECK(d.get<double>("a") == 1.5);
    CHECK(d.get<double>("b") == 1e-4);
    CHECK(d.get<float>("a") == 1.5f);
    CHECK(d.get<int>("c") == -3);
    CHECK(d.get<long>("d") == 42L);
    CHECK(d.get<std::size_t>("d") == 42u);
    CHECK(d.get<int>("e") == 7);
    CHECK(d.get<int>("f") == 2000);  // integral floats are accepted as integers
    CHECK(d.get<std::string>("kernel") == "Wendland.C2");
    CHECK(d.get<std::string>("field") == "p_rgh");
    CHECK(d.get<std::string>("scheme") == "div(phi,U)");
    for (const char* k : {"on1", "on2", "on3"}) CHECK(d.get<bool>(k));
    for (const char* k : {"off1", "off2", "off3"}) CHECK_FALSE(d.get<bool>(k));
    CHECK(d.get<std::string>("s") == "a \"quoted\" string // not a comment");
    CHECK(d.get<std::string>("path") == "C:\\temp");
    CHECK(d.valueText("s") == "\"a \\\"quoted\\\" string // not a comment\"");
}

TEST_CASE("lists, nested lists and vectors", "[dictionary]") {
    const Dictionary d = Dictionary::fromString(R"(
        gravity (0 -9.81 0);
        plane   (1 2);
        probes  ((0 0.1) (0.5 0.2 ));
        fields  (x:vector id:label "with space");
        counted 3(1 2 3);
        ints    (1 -2 3);
        empty   ();
        regions ( box { min (0 0); max (1 1); } ball { radius 0.5; } );
        multi   uniform 3;
    )");
    CHECK(d.get<std::vector<double>>("gravity") == std::vector<double>{0, -9.81, 0});
    const Eigen::Vector3d g = d.get<Eigen::Vector3d>("gravity");
    CHECK(g == Eigen::Vector3d(0, -9.81, 0));
    CHECK(d.get<Eigen::Vector2d>("plane") == Eigen::Vector2d(1, 2));
    CHECK(d.get<std::vector<std::vector<double>>>("probes") ==
          std::vector<std::vector<double>>{{0, 0.1}, {0.5, 0.2}});
    CHECK(d.get<std::vector<std::string>>("fields") == std::vector<std::string>{"x:vector", "id:label", "with space"});
    CHECK(d.get<std::vector<double>>("counted") == std::vector<double>{1, 2, 3});
    CHECK(d.get<std::vector<int>>("ints") == std::vector<int>{1, -2, 3});
    CHECK(d.get<std::vector<double>>("empty").empty());
    CHECK(d.valueText("gravity") == "(0 -9.81 0)");
    CHECK(d.valueText("probes") == "((0 0.1) (0.5 0.2))");
    CHECK(d.valueText("multi") == "uniform 3");

    // Dictionaries inside lists are kept as "word dict" pairs.
    const auto& items = d.value("regions").at(0).items;
    REQUIRE(items.size() == 4);
    CHECK(items[0].kind == sph::ValueNode::Kind::Word);
    CHECK(items[0].text == "box");
    REQUIRE(items[1].kind == sph::ValueNode::Kind::Dict);
    CHECK(items[1].dict->name() == "box");
    CHECK(items[1].dict->get<Eigen::Vector2d>("max") == Eigen::Vector2d(1, 1));
    CHECK(items[3].dict->get<double>("radius") == 0.5);
}

TEST_CASE("sub-dictionaries and paths", "[dictionary]") {
    const Dictionary d = Dictionary::fromString(controlDict, "system/controlDict");
    REQUIRE(d.isDict("functions"));
    CHECK_FALSE(d.isDict("endTime"));
    CHECK_FALSE(d.isDict("nothing"));
    const Dictionary& front = d.subDict("functions").subDict("front");
    CHECK(front.name() == "front");
    CHECK(front.scope() == "functions/front");
    CHECK(front.line() == 22);
    CHECK(front.get<std::string>("type") == "surgeFront");
    CHECK(&d.lookupPath("functions/front") == &front);
    CHECK(d.subDictPtr("functions") == &d.subDict("functions"));
    CHECK(d.subDictPtr("absent") == nullptr);
    CHECK(d.subDict("functions").line() == 20);
    CHECK(d.subDict("functions").endLine() == 23);
}

TEST_CASE("both comment styles are skipped", "[dictionary]") {
    const Dictionary d = Dictionary::fromString("a 1; // b 2;\n/* c 3;\n d 4; */ e 5; /**/ f/*x*/6;\n");
    CHECK(d.keys() == std::vector<std::string>{"a", "e", "f"});
    CHECK(d.get<int>("f") == 6);
    CHECK(d.lineOf("e") == 3);
}

TEST_CASE("values parsed from the sample controlDict", "[dictionary]") {
    const Dictionary d = Dictionary::fromString(controlDict, "system/controlDict");
    CHECK(d.get<std::string>("application") == "liquidSph");
    CHECK(d.get<double>("endTime") == 1.5);
    CHECK(d.getPositive("deltaT") == 1e-4);
    CHECK(d.get<bool>("adjustTimeStep"));
    CHECK(d.get<std::string>("name") == "a quoted string");
    CHECK(d.getWord("startFrom", {"firstTime", "startTime", "latestTime"}) == "latestTime");
    CHECK(d.getOrDefault<double>("startTime", 0.25) == 0.25);
    CHECK(d.getOrDefault<double>("endTime", 9.0) == 1.5);
    CHECK(d.getOrDefault("missingName", "fallback") == "fallback");
    CHECK(d.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii") == "ascii");
    CHECK(d.getInRange("depth", 0, 1) == 0.4);
}

TEST_CASE("$macro and scoped $a/b macro", "[dictionary]") {
    const Dictionary d = Dictionary::fromString(controlDict, "system/controlDict");
    CHECK(d.get<double>("halfDepth") == 0.4);
    CHECK(d.get<std::string>("other") == "surgeFront");

    const Dictionary e = Dictionary::fromString(R"(
        origin (1 2 3);
        outer
        {
            dx 0.5;
            inner { spacing $dx; at $origin; tagged (a $dx b); }
        }
        braces ${outer/inner/spacing};
        copy $outer;
    )");
    const Dictionary& inner = e.lookupPath("outer/inner");
    CHECK(inner.get<double>("spacing") == 0.5);                      // from the enclosing dict
    CHECK(inner.get<Eigen::Vector3d>("at") == Eigen::Vector3d(1, 2, 3));  // from the top level
    CHECK(inner.valueText("tagged") == "(a 0.5 b)");
    CHECK(e.get<double>("braces") == 0.5);
    REQUIRE(e.isDict("copy"));  // a macro naming a dictionary copies it
    CHECK(e.subDict("copy").name() == "copy");
    CHECK(e.lookupPath("copy/inner").get<double>("spacing") == 0.5);
}

TEST_CASE("duplicates: last value wins in place, sub-dictionaries merge", "[dictionary]") {
    const Dictionary d = Dictionary::fromString(R"(
        a 1;
        b 2;
        a 3;
        s { x 1; y 2; }
        s { y 5; z 6; }
    )");
    CHECK(d.keys() == std::vector<std::string>{"a", "b", "s"});
    CHECK(d.get<int>("a") == 3);
    CHECK(d.lineOf("a") == 4);  // errors point at the value that is used
    CHECK(d.subDict("s").keys() == std::vector<std::string>{"x", "y", "z"});
    CHECK(d.subDict("s").get<int>("x") == 1);
    CHECK(d.subDict("s").get<int>("y") == 5);
    CHECK(d.subDict("s").get<int>("z") == 6);
}

TEST_CASE("#include merges relative to the including file", "[dictionary]") {
    TempDir tmp;
    tmp.write("common/schemes",
              "FoamFile { object schemes; }\n"
              "kernel WendlandC2;\n"
              "depth 0.2;\n"
              "sub { a 1; b 2; }\n");
    tmp.write("common/part", "c 3;\n");
    const std::string path = tmp.write("case/system/controlDict",
                                       "FoamFile { object controlDict; }\n"
                                       "depth 0.1;\n"
                                       "#include \"../../common/schemes\"\n"
                                       "sub { #include \"../../common/part\" b 20; }\n"
                                       "depth 0.4;\n"
                                       "half $depth;\n");
    const Dictionary d = Dictionary::fromFile(path);
    CHECK(d.keys() == std::vector<std::string>{"depth", "kernel", "sub", "half"});
    CHECK(d.subDict("FoamFile").get<std::string>("object") == "controlDict");  // included header is dropped
    CHECK(d.get<std::string>("kernel") == "WendlandC2");
    CHECK(d.get<double>("depth") == 0.4);
    CHECK(d.get<double>("half") == 0.4);
    CHECK(d.subDict("sub").keys() == std::vector<std::string>{"a", "b", "c"});
    CHECK(d.subDict("sub").get<int>("b") == 20);
    CHECK(d.subDict("sub").get<int>("c") == 3);
    // Entries remember the file they came from.
    const std::string schemes = (fs::path(path).parent_path() / "../../common/schemes").lexically_normal().string();
    CHECK(d.fileOf("kernel") == schemes);
    CHECK(d.lineOf("kernel") == 2);
    CHECK(d.fileOf("depth") == path);

    // #includeIfPresent tolerates a missing file.
    const std::string opt = tmp.write("opt", "a 1;\n#includeIfPresent \"nothere\"\nb 2;\n");
    CHECK(Dictionary::fromFile(opt).keys() == std::vector<std::string>{"a", "b"});
}

// ------------------------------------------------------------------ editing

TEST_CASE("set, remove and toString round trip", "[dictionary]") {
    Dictionary d = Dictionary::fromString(controlDict, "system/controlDict");
    d.set("endTime", "2.5");
    d.set("functions/front/writeInterval", "0.02;");
    d.set("functions/back/type", "\"surge front\"");
    d.set("newDict/inner/value", "(1 2 3)");
    d.set("fromMacro", "$depth");
    d.set("box", "{ min (0 0); max (1 1); }");
    CHECK(d.get<double>("endTime") == 2.5);
    CHECK(d.lineOf("endTime") == 0);
    CHECK(d.keys()[2] == "endTime");  // replaced in place
    CHECK(d.lookupPath("functions/front").get<double>("writeInterval") == 0.02);
    CHECK(d.lookupPath("functions/back").get<std::string>("type") == "surge front");
    CHECK(d.lookupPath("newDict/inner").get<Eigen::Vector3d>("value") == Eigen::Vector3d(1, 2, 3));
    CHECK(d.get<double>("fromMacro") == 0.4);
    CHECK(d.subDict("box").get<Eigen::Vector2d>("max") == Eigen::Vector2d(1, 1));

    CHECK(d.remove("functions/front/type"));
    CHECK_FALSE(d.lookupPath("functions/front").found("type"));
    CHECK(d.remove("probes"));
    CHECK_FALSE(d.found("probes"));
    CHECK_FALSE(d.remove("probes"));
    CHECK_FALSE(d.remove("no/such/path"));

    const std::string text = d.toString();
    const Dictionary back = Dictionary::fromString(text, "written");
    CHECK(back == d);
    CHECK(back.toString() == text);
    CHECK(back.subDict("FoamFile").get<std::string>("object") == "controlDict");
    CHECK(text.find("FoamFile") < text.find("application"));

    Dictionary changed = back;
    changed.set("endTime", "3");
    CHECK(changed != back);
}

TEST_CASE("toString layout", "[dictionary]") {
    const Dictionary d = Dictionary::fromString(
        "a 1;\nveryLongKeywordName (0 1);\nsub { s \"x y\"; list (p { q 1; }); }\nempty;\n\"odd key\" 2;\n");
    CHECK(d.toString() ==
          "a               1;\n"
          "veryLongKeywordName (0 1);\n"
          "sub\n"
          "{\n"
          "    s               \"x y\";\n"
          "    list            (p { q 1; });\n"
          "}\n"
          "\n"
          "empty;\n"
          "\"odd key\"       2;\n");
    CHECK(Dictionary::fromString(d.toString()) == d);
    CHECK(d.valueText("sub") == "{\n    s               \"x y\";\n    list            (p { q 1; });\n}");
}

// ------------------------------------------------------------------ errors

TEST_CASE("error: wrong value type names file, line and expected type", "[dictionary][errors]") {
    const Dictionary d = Dictionary::fromString(
        "a 1;\nendTime abc;\ng (0 1);\nn -3;\nf 1.5;\nb maybe;\nl (1 x);\ns (a b);\nsub { }\nbig 3000000000;\n",
        "system/controlDict");
    auto e = errorOf([&] { d.get<double>("endTime"); });
    CHECK(std::string(e.what()) == "system/controlDict:2: keyword 'endTime': expected a number, got 'abc'");
    CHECK(e.file() == "system/controlDict");
    CHECK(e.line() == 2);
    CHECK(e.message() == "keyword 'endTime': expected a number, got 'abc'");

    CHECK(std::string(errorOf([&] { d.get<Eigen::Vector3d>("g"); }).what()) ==
          "system/controlDict:3: keyword 'g': expected a list of 3 numbers, got '(0 1)'");
    CHECK(std::string(errorOf([&] { d.get<std::size_t>("n"); }).what()) ==
          "system/controlDict:4: keyword 'n': expected a non-negative integer, got '-3'");
    CHECK(std::string(errorOf([&] { d.get<int>("f"); }).what()) ==
          "system/controlDict:5: keyword 'f': expected an integer, got '1.5'");
    CHECK(std::string(errorOf([&] { d.get<int>("big"); }).what()) ==
          "system/controlDict:10: keyword 'big': expected an integer, got '3000000000'");
    CHECK(std::string(errorOf([&] { d.get<bool>("b"); }).what()) ==
          "system/controlDict:6: keyword 'b': expected a switch (yes/no, on/off, true/false), got 'maybe'");
    CHECK(std::string(errorOf([&] { d.get<std::vector<double>>("l"); }).what()) ==
          "system/controlDict:7: keyword 'l': expected a list of numbers, got '(1 x)'");
    CHECK(std::string(errorOf([&] { d.get<std::string>("s"); }).what()) ==
          "system/controlDict:8: keyword 's': expected a word or string, got '(a b)'");
    CHECK(std::string(errorOf([&] { d.get<double>("sub"); }).what()) ==
          "system/controlDict:9: keyword 'sub': expected a number, got a sub-dictionary");
    CHECK(std::string(errorOf([&] { d.subDict("a"); }).what()) ==
          "system/controlDict:1: keyword 'a': expected a sub-dictionary { ... }, got '1'");
    CHECK(std::string(errorOf([&] { d.subDictPtr("a"); }).what()) ==
          "system/controlDict:1: keyword 'a': expected a sub-dictionary { ... }, got '1'");
    // getOrDefault falls back only when absent.
    CHECK(errorOf([&] { d.getOrDefault<double>("endTime", 1.0); }).line() == 2);
}

TEST_CASE("error: missing keyword names the dictionary and its lines", "[dictionary][errors]") {
    const Dictionary d = Dictionary::fromString(controlDict, "system/controlDict");
    auto e = errorOf([&] { d.get<double>("writeInterval"); });
    CHECK(std::string(e.what()) ==
          "system/controlDict: keyword 'writeInterval' is missing from dictionary 'controlDict' "
          "(file system/controlDict)");
    CHECK(e.line() == 0);

    const Dictionary& front = d.lookupPath("functions/front");
    e = errorOf([&] { front.getPositive("endTime"); });
    CHECK(std::string(e.what()) ==
          "system/controlDict:22: keyword 'endTime' is missing from dictionary 'functions/front' "
          "(lines 22-22 of system/controlDict)");

    e = errorOf([&] { d.lookupPath("functions/back"); });
    CHECK_THAT(e.what(), Contains("keyword 'back' is missing from dictionary 'functions'"));
    CHECK(e.line() == 20);

    // A near miss is suggested.
    const Dictionary t = Dictionary::fromString("endTme 1;\n", "system/controlDict");
    CHECK(std::string(errorOf([&] { t.get<double>("endTime"); }).what()) ==
          "system/controlDict: keyword 'endTime' is missing from dictionary 'controlDict' "
          "(file system/controlDict); did you mean 'endTme' (line 1)?");
    CHECK(errorOf([&] { t.lineOf("x"); }).file() == "system/controlDict");
}

TEST_CASE("error: invalid word lists the valid choices", "[dictionary][errors]") {
    const Dictionary d =
        Dictionary::fromString("\n\n\n\n\n\nkernel cubic;\n", "constant/schemes");
    const std::vector<std::string> valid{"cubicSpline", "WendlandC2"};
    auto e = errorOf([&] { d.getWord("kernel", valid); });
    CHECK(std::string(e.what()) == "constant/schemes:7: unknown kernel 'cubic'; valid choices are: cubicSpline, WendlandC2");
    CHECK(e.line() == 7);
    CHECK(errorOf([&] { d.getWordOrDefault("kernel", valid, "WendlandC2"); }).line() == 7);
    CHECK(d.getWordOrDefault("other", valid, "WendlandC2") == "WendlandC2");
}

TEST_CASE("error: bounds checks name the bound", "[dictionary][errors]") {
    const Dictionary d = Dictionary::fromString("deltaT -1e-4;\nalpha 1.5;\nzero 0;\n", "system/controlDict");
    CHECK(std::string(errorOf([&] { d.getPositive("deltaT"); }).what()) ==
          "system/controlDict:1: keyword 'deltaT': expected a positive number (> 0), got -1e-4");
    CHECK(std::string(errorOf([&] { d.getPositive("zero"); }).what()) ==
          "system/controlDict:3: keyword 'zero': expected a positive number (> 0), got 0");
    CHECK(std::string(errorOf([&] { d.getInRange("alpha", 0, 1); }).what()) ==
          "system/controlDict:2: keyword 'alpha': expected a number in the range [0, 1], got 1.5");
    CHECK(d.getInRange("alpha", 1.5, 1.5) == 1.5);
}

TEST_CASE("error: checkKeys catches typos", "[dictionary][errors]") {
    const Dictionary d = Dictionary::fromString("FoamFile { }\nendTime 1;\ndeltT 0.1;\n", "system/controlDict");
    auto e = errorOf([&] { d.checkKeys({"endTime", "deltaT"}); });
    CHECK(std::string(e.what()) ==
          "system/controlDict:3: unknown keyword 'deltT' in dictionary 'controlDict' (did you mean 'deltaT'?); "
          "allowed keywords are: endTime, deltaT");
    CHECK_NOTHROW(d.checkKeys({"endTime", "deltT"}));
}

TEST_CASE("error: fail() and errorAt() locate the keyword", "[dictionary][errors]") {
    const Dictionary d = Dictionary::fromString("a 1;\nsub\n{\n    b 2;\n}\n", "f");
    CHECK(std::string(errorOf([&] { d.fail("a", "must be even"); }).what()) == "f:1: keyword 'a': must be even");
    CHECK(std::string(errorOf([&] { d.subDict("sub").fail("b", "bad"); }).what()) == "f:4: keyword 'b': bad");
    // An absent key falls back to the dictionary's location.
    CHECK(std::string(errorOf([&] { d.subDict("sub").fail("c", "is required"); }).what()) ==
          "f:2: keyword 'c': is required");
    CHECK(std::string(errorOf([&] { d.fail("c", "is required"); }).what()) == "f: keyword 'c': is required");
    CHECK(std::string(d.errorAt("a", "custom").what()) == "f:1: custom");
}

TEST_CASE("error: unbalanced braces and missing semicolons", "[dictionary][errors]") {
    auto parse = [](const std::string& text) { return errorOf([&] { Dictionary::fromString(text, "system/fvSchemes"); }); };

    CHECK(std::string(parse("a 1;\nsub\n{\n    b 2;\n").what()) ==
          "system/fvSchemes:3: dictionary 'sub' is missing its closing '}' (reached end of file)");
    CHECK(std::string(parse("a 1;\n}\nb 2;\n").what()) ==
          "system/fvSchemes:2: unexpected '}': no dictionary is open here (too many closing braces?)");
    CHECK(std::string(parse("sub\n{\n    b 2\n}\n").what()) ==
          "system/fvSchemes:3: keyword 'b': missing ';' at the end of the value (found '}' on line 4)");
    CHECK(std::string(parse("a 1;\nb 2").what()) ==
          "system/fvSchemes:2: keyword 'b': missing ';' at the end of the value (reached end of file)");
    CHECK(std::string(parse("a 1\nsub { }\n").what()) ==
          "system/fvSchemes:1: keyword 'a': missing ';' at the end of the value (found '{' on line 2)");
    CHECK(std::string(parse("a (1 2;\nb 3;\n").what()) ==
          "system/fvSchemes:1: keyword 'a': list opened at line 1 is missing its closing ')' (found ';' on line 1)");
    CHECK(std::string(parse("a (1 (2 3)\n").what()) ==
          "system/fvSchemes:1: keyword 'a': list opened at line 1 is missing its closing ')' (reached end of file)");
    CHECK(std::string(parse("a 1);\n").what()) ==
          "system/fvSchemes:1: keyword 'a': unexpected ')' without a matching '('");
    CHECK(std::string(parse("\n(1 2);\n").what()) == "system/fvSchemes:2: expected a keyword, got '('");

    // A forgotten ';' that swallows the next line is hinted at by the getter.
    const Dictionary d = Dictionary::fromString("endTime 1.5\ndeltaT 1e-4;\n", "system/controlDict");
    CHECK(std::string(errorOf([&] { d.get<double>("endTime"); }).what()) ==
          "system/controlDict:1: keyword 'endTime': expected a number, got '1.5 deltaT 1e-4' "
          "(missing ';' at the end of line 1?)");
}

TEST_CASE("error: unterminated comment, string and macro", "[dictionary][errors]") {
    auto parse = [](const std::string& text) { return errorOf([&] { Dictionary::fromString(text, "constant/x"); }); };
    auto e = parse("a 1;\n\n/* never closed\nb 2;\n");
    CHECK(std::string(e.what()) == "constant/x:3: unterminated comment: '/*' has no matching '*/'");
    CHECK(e.line() == 3);
    CHECK(std::string(parse("a 1;\nname \"open;\nb 2;\n").what()) ==
          "constant/x:2: unterminated string: missing closing '\"'");
    CHECK(std::string(parse("a 1;\nb $;\n").what()) == "constant/x:2: '$' must be followed by a keyword name");
    CHECK(std::string(parse("#inputMode merge\n").what()) ==
          "constant/x:1: unknown directive '#inputMode'; supported directives are: #include, #includeIfPresent");
}

TEST_CASE("error: unknown macros", "[dictionary][errors]") {
    auto parse = [](const std::string& text) { return errorOf([&] { Dictionary::fromString(text, "system/setup"); }); };
    CHECK(std::string(parse("a 1;\nb $c;\n").what()) ==
          "system/setup:2: unknown macro '$c': no keyword 'c' above this point in this or an enclosing dictionary");
    CHECK(std::string(parse("b $later;\nlater 1;\n").what()) ==
          "system/setup:1: unknown macro '$later': no keyword 'later' above this point in this or an enclosing "
          "dictionary");
    CHECK(std::string(parse("f { front { type x; } }\n\nb $f/back/type;\n").what()) ==
          "system/setup:3: unknown macro '$f/back/type': no keyword 'back' in dictionary 'f'");
    CHECK(std::string(parse("f 1;\nb $f/x;\n").what()) ==
          "system/setup:2: unknown macro '$f/x': 'f' is not a dictionary");
    CHECK(std::string(parse("f 1;\n$f;\n").what()) ==
          "system/setup:2: macro '$f' is used in place of a keyword, so it must name a dictionary");
}

TEST_CASE("error: missing files and include cycles", "[dictionary][errors]") {
    TempDir tmp;
    const std::string missing = (tmp.root / "case/system/controlDict").string();
    auto e = errorOf([&] { Dictionary::fromFile(missing); });
    CHECK(std::string(e.what()) == "cannot open dictionary file '" + missing + "'");
    CHECK(e.file() == missing);
    CHECK(e.line() == 0);

    const std::string dict = tmp.write("case/system/controlDict", "a 1;\n\n#include \"../x\"\n");
    e = errorOf([&] { Dictionary::fromFile(dict); });
    const std::string looked = (tmp.root / "case/x").string();
    CHECK(std::string(e.what()) == dict + ":3: cannot open include file '../x' (looked for '" + looked + "')");
    CHECK(e.file() == dict);
    CHECK(e.line() == 3);

    const std::string a = tmp.write("cyc/a", "x 1;\n#include \"b\"\n");
    const std::string b = tmp.write("cyc/b", "y 1;\n\n#include \"a\"\n");
    e = errorOf([&] { Dictionary::fromFile(a); });
    CHECK(std::string(e.what()) == b + ":3: include cycle: " + a + " -> " + b + " -> " + a);

    // Errors inside an included file name that file and its line.
    const std::string bad = tmp.write("inc/bad", "ok 1;\nbroken (1 2;\n");
    const std::string top = tmp.write("inc/top", "#include \"bad\"\nz 3;\n");
    e = errorOf([&] { Dictionary::fromFile(top); });
    CHECK(e.file() == bad);
    CHECK(e.line() == 2);
    const std::string stray = tmp.write("inc/stray", "}\n");
    const std::string top2 = tmp.write("inc/top2", "s {\n#include \"stray\"\n}\n");
    e = errorOf([&] { Dictionary::fromFile(top2); });
    CHECK(e.file() == stray);
    CHECK(e.line() == 1);

    // Getter errors on included entries point into the included file.
    tmp.write("inc/values", "\nkernel cubic;\n");
    const std::string top3 = tmp.write("inc/top3", "#include \"values\"\n");
    const Dictionary d = Dictionary::fromFile(top3);
    e = errorOf([&] { d.getWord("kernel", {"WendlandC2"}); });
    CHECK(e.file() == (tmp.root / "inc/values").string());
    CHECK(e.line() == 2);
}

TEST_CASE("error: set() rejects bad paths and values", "[dictionary][errors]") {
    Dictionary d = Dictionary::fromString("a 1;\n", "f");
    CHECK(std::string(errorOf([&] { d.set("a/b", "2"); }).what()) == "f:1: cannot set 'a/b': keyword 'a' is not a dictionary");
    CHECK_THAT(errorOf([&] { d.set("x//y", "2"); }).what(), Contains("invalid keyword path 'x//y'"));
    CHECK_THAT(errorOf([&] { d.set("x", "(1 2"); }).what(), Contains("missing its closing ')'"));
    CHECK_THAT(errorOf([&] { d.set("x", "1; y 2"); }).what(), Contains("unexpected 'y' after the value"));
    CHECK_FALSE(d.found("x"));
}

TEST_CASE("tokenizer classifies numbers and words", "[dictionary][tokenizer]") {
    using sph::Tokenizer;
    CHECK(Tokenizer::isNumber("1"));
    CHECK(Tokenizer::isNumber("-9.81"));
    CHECK(Tokenizer::isNumber("1e-4"));
    CHECK(Tokenizer::isNumber(".5"));
    CHECK(Tokenizer::isNumber("+2"));
    CHECK_FALSE(Tokenizer::isNumber("inf"));
    CHECK_FALSE(Tokenizer::isNumber("1e"));
    CHECK_FALSE(Tokenizer::isNumber("-"));
    CHECK_FALSE(Tokenizer::isNumber("1-2"));
    CHECK_FALSE(Tokenizer::isNumber("Wendland.C2"));

    const auto t = Tokenizer("a\n  \"s\" $m #include 2(x)", "file").tokenize();
    REQUIRE(t.size() == 6);
    CHECK(t[0].kind == sph::Token::Kind::Word);
    CHECK(t[1].kind == sph::Token::Kind::String);
    CHECK(t[1].line == 2);
    CHECK(t[2].kind == sph::Token::Kind::Macro);
    CHECK(t[2].text == "m");
    CHECK(t[3].kind == sph::Token::Kind::Directive);
    CHECK(t[3].text == "include");
    CHECK(t[4].kind == sph::Token::Kind::Word);  // "2(x)" reads as one word, like OpenFOAM
    CHECK(t[4].text == "2(x)");
    CHECK(t[5].kind == sph::Token::Kind::End);
}
