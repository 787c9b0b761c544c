// BVH import: the accepted syntax, the conversion to a Motion, and every malformed input we could
// think of (each with its exact message and line).
#include <sys/resource.h>

#include <chrono>
#include <fstream>
#include <random>

#include "core/formats/bvh.h"
#include "tests/support/test_data.h"

namespace kosei {
namespace {

using testing::join_lines;
using testing::small_bvh_lines;
using testing::small_bvh_with_line;

std::string erase_line(int line) {
  auto l = small_bvh_lines();
  l.erase(l.begin() + (line - 1));
  return join_lines(l);
}
std::string insert_before(int line, const std::string& text) {
  auto l = small_bvh_lines();
  l.insert(l.begin() + (line - 1), text);
  return join_lines(l);
}
std::string first_lines(int count) {
  auto l = small_bvh_lines();
  l.resize(count);
  return join_lines(l);
}

// The error message of parsing `text` as "bad.bvh", or "<ok>".
std::string error_of(std::string_view text) {
  const auto r = parse_bvh_text(text, "bad.bvh");
  return r.ok() ? "<ok>" : r.error().what();
}

TEST(BvhReader, ParsesHierarchyChannelsAndValues) {
  const auto r = parse_bvh_text(join_lines(small_bvh_lines()), "ok.bvh");
  ASSERT_TRUE(r.ok()) << r.error().what();
  const BvhFile& f = *r;
  ASSERT_EQ(f.skeleton.joint_count(), 2);
  EXPECT_EQ(f.skeleton.names[0], "Hips");
  EXPECT_EQ(f.skeleton.names[1], "Chest");
  EXPECT_EQ(f.skeleton.parents, (std::vector<int>{-1, 0}));
  EXPECT_EQ(f.skeleton.offsets[1], Vec3(0, 10, 0));
  EXPECT_EQ(f.skeleton.channels[1],
            (std::vector<Channel>{Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}));
  EXPECT_EQ(f.skeleton.channels[0].size(), 6u);
  EXPECT_FALSE(f.skeleton.end_sites[0].has_value());
  ASSERT_TRUE(f.skeleton.end_sites[1].has_value());
  EXPECT_EQ(*f.skeleton.end_sites[1], Vec3(0, 5, 0));
  EXPECT_EQ(f.frame_count, 2);
  EXPECT_EQ(f.channel_count, 9);
  EXPECT_EQ(f.frame_time, 0.0333333);
  ASSERT_EQ(f.values.size(), 18u);
  EXPECT_EQ(f.values[3], 10.0);
  EXPECT_EQ(f.values[17], -7.0);
  EXPECT_EQ(problem_of(validate_skeleton(f.skeleton)), "");
}

TEST(BvhReader, BomCrlfAndTabsParseLikeThePlainFile) {
  const std::string text = "\xEF\xBB\xBF" + join_lines(small_bvh_lines(), "\r\n");
  const auto plain = parse_bvh_text(join_lines(small_bvh_lines()), "ok.bvh");
  const auto r = parse_bvh_text(text, "crlf.bvh");
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r->skeleton.names, plain->skeleton.names);
  EXPECT_EQ(r->skeleton.channels, plain->skeleton.channels);
  EXPECT_EQ(r->values, plain->values);
  EXPECT_EQ(r->skeleton.names[0], "Hips");  // no '\r' left in the name
}

TEST(BvhReader, CrlfAndLoneCrCountLinesCorrectly) {
  auto l = small_bvh_lines();
  l[19] = "1 2 3";
  EXPECT_EQ(error_of("\xEF\xBB\xBF" + join_lines(l, "\r\n")),
            "bad.bvh:20: frame 2 has 3 numbers, expected 9");
  EXPECT_EQ(error_of(join_lines(l, "\r")), "bad.bvh:20: frame 2 has 3 numbers, expected 9");
  EXPECT_TRUE(parse_bvh_text(join_lines(small_bvh_lines(), "\r"), "cr.bvh").ok());
}

TEST(BvhReader, AcceptsScientificNotationSignsAndBlankLines) {
  auto l = small_bvh_lines();
  l[18] = "  1e-3\t+2.5E+01 -0.0 1E2 .5 -.25 5. 6 7  ";
  l.insert(l.begin() + 19, "   ");
  l.push_back("");
  l.push_back("\t");
  const auto r = parse_bvh_text(join_lines(l), "sci.bvh");
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r->values[0], 1e-3);
  EXPECT_EQ(r->values[1], 25.0);
  EXPECT_TRUE(std::signbit(r->values[2]));
  EXPECT_EQ(r->values[3], 100.0);
  EXPECT_EQ(r->values[4], 0.5);
  EXPECT_EQ(r->values[5], -0.25);
  EXPECT_EQ(r->values[6], 5.0);
  EXPECT_EQ(r->values[9], -1.0);
}

TEST(BvhReader, AcceptsNamesWithSpacesAndColonsBracesOnTheSameLineAndAnyKeywordCase) {
  const std::string text =
      "hierarchy\nroot mixamorig:Hips {\n offset 1 2 3\n channels 2 yrotation XROTATION\n"
      " joint Left Upper Arm{\n  OFFSET 0 1 0\n  End site { OFFSET 0 1 0 }\n }\n}\n"
      "motion\nFrames :\t1\nFrame Time : 0.01\n45 90\n";
  const auto r = parse_bvh_text(text, "names.bvh");
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r->skeleton.names, (std::vector<std::string>{"mixamorig:Hips", "Left Upper Arm"}));
  EXPECT_EQ(r->skeleton.channels[0],
            (std::vector<Channel>{Channel::Yrotation, Channel::Xrotation}));
  EXPECT_TRUE(r->skeleton.channels[1].empty());  // no CHANNELS line: no channels
  EXPECT_EQ(*r->skeleton.end_sites[1], Vec3(0, 1, 0));
  EXPECT_EQ(r->channel_count, 2);
  EXPECT_EQ(r->values, (std::vector<double>{45, 90}));
}

TEST(BvhReader, ReadsTheSharedFilesFaithfully) {
  const std::string salsa = testing::shared_data("cmu-salsa/60_10_scaled.bvh");
  const std::string bandai = testing::shared_data("bandai-styles/dataset-2_walk_normal_001.bvh");
  KOSEI_REQUIRE_FILE(salsa);
  KOSEI_REQUIRE_FILE(bandai);
  std::ifstream in(salsa, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto r = parse_bvh_text(text, salsa);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r->skeleton.joint_count(), 43);
  EXPECT_EQ(r->channel_count, 132);
  EXPECT_EQ(r->frame_count, 1197);
  EXPECT_EQ(r->frame_time, 0.008333);
  EXPECT_EQ(r->skeleton.names[0], "hip");
  EXPECT_EQ(r->skeleton.channels[0][3], Channel::Zrotation);
  EXPECT_EQ(r->skeleton.channels[0][4], Channel::Yrotation);
  EXPECT_EQ(r->skeleton.channels[1],
            (std::vector<Channel>{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}));
  EXPECT_EQ(r->values[0], -0.724273);
  EXPECT_EQ(r->values[3], -76.009003);

  const auto m = load_bvh(bandai);
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->joint_count(), 22);
  EXPECT_EQ(m->frame_time, 1.0 / 30.0);
  EXPECT_FALSE(m->translations.empty());  // every joint has position channels
  for (int j = 0; j < m->joint_count(); ++j)
    EXPECT_EQ(m->skeleton.channels[j].size(), 6u) << m->skeleton.names[j];
}

// ---- Malformed input: hierarchy ------------------------------------------------------------

TEST(BvhReaderErrors, EmptyFileWhitespaceAndBomOnly) {
  EXPECT_EQ(error_of(""), "bad.bvh:1: file is empty");
  EXPECT_EQ(error_of(" \n\t\r\n  "), "bad.bvh:1: file is empty");
  EXPECT_EQ(error_of("\xEF\xBB\xBF"), "bad.bvh:1: file is empty");
}

TEST(BvhReaderErrors, StartAndRoot) {
  EXPECT_EQ(error_of("HIERARCH\n"),
            "bad.bvh:1: expected HIERARCHY at the start of the file, found 'HIERARCH'");
  EXPECT_EQ(error_of(small_bvh_with_line(2, "JOINT Hips")),
            "bad.bvh:2: expected ROOT after HIERARCHY, found 'JOINT'");
  EXPECT_EQ(error_of("HIERARCHY\n"), "bad.bvh:1: expected ROOT after HIERARCHY, found end of file");
  EXPECT_EQ(error_of(small_bvh_with_line(2, "ROOT")),
            "bad.bvh:2: expected a joint name after ROOT");
  EXPECT_EQ(error_of(insert_before(16, "ROOT Other")), "bad.bvh:16: more than one ROOT");
  EXPECT_EQ(error_of(small_bvh_with_line(6, "\tROOT Chest")),
            "bad.bvh:6: ROOT inside joint 'Hips' (one ROOT only)");
}

TEST(BvhReaderErrors, Offset) {
  EXPECT_EQ(error_of(small_bvh_with_line(8, "\t\tOFFSET 0 10")),
            "bad.bvh:8: expected 3 numbers after OFFSET, found 2");
  EXPECT_EQ(error_of(small_bvh_with_line(8, "\t\tOFFSET 0 10 0 4")),
            "bad.bvh:8: expected 3 numbers after OFFSET, found 4");
  EXPECT_EQ(error_of(small_bvh_with_line(8, "\t\tOFFSET")),
            "bad.bvh:8: expected 3 numbers after OFFSET, found 0");
  EXPECT_EQ(error_of(small_bvh_with_line(8, "\t\tOFFSET 0 abc 0")),
            "bad.bvh:8: expected a number after OFFSET, found 'abc'");
  EXPECT_EQ(error_of(small_bvh_with_line(8, "\t\tOFFSET 0 nan 0")),
            "bad.bvh:8: expected a number after OFFSET, found 'nan'");
  EXPECT_EQ(error_of(small_bvh_with_line(8, "\t\tOFFSET 0 inf 0")),
            "bad.bvh:8: expected a number after OFFSET, found 'inf'");
  EXPECT_EQ(error_of(small_bvh_with_line(12, "\t\t\tOFFSET 0 5")),
            "bad.bvh:12: expected 3 numbers after OFFSET, found 2");
  EXPECT_EQ(error_of(erase_line(8)), "bad.bvh:6: joint 'Chest' has no OFFSET");
  EXPECT_EQ(error_of(erase_line(12)), "bad.bvh:10: End Site of 'Chest' has no OFFSET");
  EXPECT_EQ(error_of(insert_before(9, "\t\tOFFSET 1 1 1")),
            "bad.bvh:9: second OFFSET in joint 'Chest'");
}

TEST(BvhReaderErrors, Channels) {
  EXPECT_EQ(error_of(small_bvh_with_line(9, "\t\tCHANNELS 3 Zrotation Yrotation")),
            "bad.bvh:9: CHANNELS declares 3 channels but lists 2");
  EXPECT_EQ(error_of(small_bvh_with_line(9, "\t\tCHANNELS 2 Zrotation Yrotation Xrotation")),
            "bad.bvh:9: CHANNELS declares 2 channels but lists 3");
  EXPECT_EQ(error_of(small_bvh_with_line(9, "\t\tCHANNELS 3 Zrotation Wrotation Xrotation")),
            "bad.bvh:9: unknown channel 'Wrotation'");
  EXPECT_EQ(error_of(small_bvh_with_line(9, "\t\tCHANNELS 3 Zrotation Yrotation Zrotation")),
            "bad.bvh:9: channel 'Zrotation' is listed twice");
  EXPECT_EQ(error_of(small_bvh_with_line(9, "\t\tCHANNELS 7 Zrotation Yrotation Xrotation")),
            "bad.bvh:9: expected a channel count from 0 to 6 after CHANNELS, found '7'");
  EXPECT_EQ(error_of(small_bvh_with_line(9, "\t\tCHANNELS -1")),
            "bad.bvh:9: expected a channel count from 0 to 6 after CHANNELS, found '-1'");
  EXPECT_EQ(error_of(small_bvh_with_line(9, "\t\tCHANNELS three Zrotation")),
            "bad.bvh:9: expected a channel count from 0 to 6 after CHANNELS, found 'three'");
  EXPECT_EQ(error_of(small_bvh_with_line(9, "\t\tCHANNELS")),
            "bad.bvh:9: expected a channel count from 0 to 6 after CHANNELS, found end of line");
  EXPECT_EQ(error_of(insert_before(10, "\t\tCHANNELS 1 Xposition")),
            "bad.bvh:10: second CHANNELS in joint 'Chest'");
  auto l = small_bvh_lines();
  l[4] = "\tCHANNELS 0";
  l[8] = "\t\tCHANNELS 0";
  EXPECT_EQ(error_of(join_lines(l)),
            "bad.bvh:15: no joint has channels; there is nothing to animate");
}

TEST(BvhReaderErrors, JointsAndEndSites) {
  EXPECT_EQ(error_of(small_bvh_with_line(6, "\tJOINT Hips")),
            "bad.bvh:6: joint name 'Hips' is used twice (first on line 2)");
  EXPECT_EQ(error_of(small_bvh_with_line(6, "\tJOINT")),
            "bad.bvh:6: expected a joint name after JOINT");
  EXPECT_EQ(error_of(erase_line(7)), "bad.bvh:7: expected '{' after JOINT, found 'OFFSET'");
  EXPECT_EQ(error_of(small_bvh_with_line(10, "\t\tEnd Sight")),
            "bad.bvh:10: expected 'Site' after 'End', found 'Sight'");
  EXPECT_EQ(error_of(small_bvh_with_line(11, "\t\t(")),
            "bad.bvh:11: expected '{' after End Site, found '('");
  EXPECT_EQ(error_of(insert_before(12, "\t\t\tCHANNELS 3 Zrotation Yrotation Xrotation")),
            "bad.bvh:12: unexpected 'CHANNELS' in End Site of 'Chest'");
  EXPECT_EQ(error_of(insert_before(12, "\t\t\tEnd Site")),
            "bad.bvh:12: unexpected 'End' in End Site of 'Chest'");
  EXPECT_EQ(error_of(insert_before(14, "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 1 0\n\t\t}")),
            "bad.bvh:14: joint 'Chest' has more than one End Site");
  EXPECT_EQ(error_of(insert_before(9, "\t\tROTATION 1 2 3")),
            "bad.bvh:9: unexpected 'ROTATION' in joint 'Chest'");
}

TEST(BvhReaderErrors, UnbalancedBraces) {
  EXPECT_EQ(error_of(erase_line(15)), "bad.bvh:15: missing '}' for joint 'Hips' opened on line 2");
  // Without the End Site's '}', the joint's '}' closes the End Site and the root's the joint.
  EXPECT_EQ(error_of(erase_line(13)), "bad.bvh:15: missing '}' for joint 'Hips' opened on line 2");
  EXPECT_EQ(error_of(first_lines(9)), "bad.bvh:9: missing '}' for joint 'Chest' opened on line 6");
  EXPECT_EQ(error_of(first_lines(12)),
            "bad.bvh:12: missing '}' for End Site of 'Chest' opened on line 10");
  EXPECT_EQ(error_of(insert_before(16, "}")),
            "bad.bvh:16: expected MOTION after the hierarchy, found '}'");
  EXPECT_EQ(error_of(small_bvh_with_line(7, "\t}")),
            "bad.bvh:7: expected '{' after JOINT, found '}'");
}

// ---- Malformed input: motion header and frames -----------------------------------------------

TEST(BvhReaderErrors, MissingMotionSection) {
  EXPECT_EQ(error_of(first_lines(15)), "bad.bvh:15: missing MOTION section");
  EXPECT_EQ(error_of(small_bvh_with_line(16, "MOTIONS")),
            "bad.bvh:16: expected MOTION after the hierarchy, found 'MOTIONS'");
  EXPECT_EQ(error_of(first_lines(16)),
            "bad.bvh:16: expected 'Frames:' after MOTION, found end of file");
}

TEST(BvhReaderErrors, FrameCount) {
  EXPECT_EQ(error_of(small_bvh_with_line(17, "Frame Time: 0.03")),
            "bad.bvh:17: expected 'Frames:' after MOTION, found 'Frame'");
  const std::string expected =
      "bad.bvh:17: expected a frame count from 1 to 2147483647 after 'Frames:', found ";
  EXPECT_EQ(error_of(small_bvh_with_line(17, "Frames: -1")), expected + "'-1'");
  EXPECT_EQ(error_of(small_bvh_with_line(17, "Frames: 0")), expected + "'0'");
  EXPECT_EQ(error_of(small_bvh_with_line(17, "Frames: 1.5")), expected + "'1.5'");
  EXPECT_EQ(error_of(small_bvh_with_line(17, "Frames: 2147483648")), expected + "'2147483648'");
  EXPECT_EQ(error_of(small_bvh_with_line(17, "Frames: 99999999999999999999999")),
            expected + "'99999999999999999999999'");
  EXPECT_EQ(error_of(small_bvh_with_line(17, "Frames:")), expected + "end of line");
}

TEST(BvhReaderErrors, FrameTime) {
  EXPECT_EQ(error_of(erase_line(18)), "bad.bvh:18: expected 'Frame Time:' after 'Frames:'");
  EXPECT_EQ(error_of(small_bvh_with_line(18, "Frame Rate: 30")),
            "bad.bvh:18: expected 'Frame Time:' after 'Frames:'");
  const std::string expected =
      "bad.bvh:18: expected a positive frame time after 'Frame Time:', found ";
  EXPECT_EQ(error_of(small_bvh_with_line(18, "Frame Time: 0")), expected + "'0'");
  EXPECT_EQ(error_of(small_bvh_with_line(18, "Frame Time: -0.1")), expected + "'-0.1'");
  EXPECT_EQ(error_of(small_bvh_with_line(18, "Frame Time: nan")), expected + "'nan'");
  EXPECT_EQ(error_of(small_bvh_with_line(18, "Frame Time: inf")), expected + "'inf'");
  EXPECT_EQ(error_of(small_bvh_with_line(18, "Frame Time:")), expected + "end of line");
  EXPECT_EQ(error_of(small_bvh_with_line(18, "Frame Time: 0.03 0.04")),
            "bad.bvh:18: unexpected '0.04' after the frame time");
}

TEST(BvhReaderErrors, NumbersPerFrameLine) {
  EXPECT_EQ(error_of(small_bvh_with_line(20, "1 2 3 4 5 6 7 8")),
            "bad.bvh:20: frame 2 has 8 numbers, expected 9");
  EXPECT_EQ(error_of(small_bvh_with_line(19, "1 2 3 4 5 6 7 8 9 10")),
            "bad.bvh:19: frame 1 has 10 numbers, expected 9");
  EXPECT_EQ(error_of(small_bvh_with_line(19, "1 2 3 4 5 6 7 8 9 10 x")),
            "bad.bvh:19: frame 1 has 11 numbers, expected 9");
  // A wrapped frame is two short lines, not one frame.
  EXPECT_EQ(error_of(small_bvh_with_line(20, "1 2 3 4\n5 6 7 8 9")),
            "bad.bvh:20: frame 2 has 4 numbers, expected 9");
}

TEST(BvhReaderErrors, BadValuesInFrames) {
  EXPECT_EQ(error_of(small_bvh_with_line(19, "1 2 3 nan 5 6 7 8 9")),
            "bad.bvh:19: non-finite value 'nan'");
  EXPECT_EQ(error_of(small_bvh_with_line(19, "1 2 3 4 -inf 6 7 8 9")),
            "bad.bvh:19: non-finite value '-inf'");
  EXPECT_EQ(error_of(small_bvh_with_line(20, "1 2 3 4 5 infinity 7 8 9")),
            "bad.bvh:20: non-finite value 'infinity'");
  EXPECT_EQ(error_of(small_bvh_with_line(19, "1 2 3 4 5 1e999 7 8 9")),
            "bad.bvh:19: value out of range '1e999'");
  EXPECT_EQ(error_of(small_bvh_with_line(19, "1 2 3 4 5 1.0x 7 8 9")),
            "bad.bvh:19: expected a number, found '1.0x'");
  EXPECT_EQ(error_of(small_bvh_with_line(19, "1 2 3 4 5 6,5 7 8 9")),
            "bad.bvh:19: expected a number, found '6,5'");
  EXPECT_EQ(error_of(small_bvh_with_line(19, "1 2 3 4 5 +-6 7 8 9")),
            "bad.bvh:19: expected a number, found '+-6'");
  EXPECT_EQ(error_of(small_bvh_with_line(19, "1 2 3 4 5 - 7 8 9")),
            "bad.bvh:19: expected a number, found '-'");
  EXPECT_EQ(error_of(small_bvh_with_line(20, std::string("1 2 3 \x01\x02\xff 5 6 7 8 9"))),
            "bad.bvh:20: expected a number, found '\\x01\\x02\\xff'");
}

TEST(BvhReaderErrors, FewerOrMoreFramesThanDeclared) {
  EXPECT_EQ(error_of(small_bvh_with_line(17, "Frames: 3")),
            "bad.bvh:17: 'Frames:' declares 3 frames, but the file has 2");
  EXPECT_EQ(error_of(first_lines(18)),
            "bad.bvh:17: 'Frames:' declares 2 frames, but the file has 0");
  EXPECT_EQ(error_of(small_bvh_with_line(17, "Frames: 1")),
            "bad.bvh:20: more frames than the 1 declared by 'Frames:'");
  auto l = small_bvh_lines();
  l.push_back("");
  l.push_back("1 2 3 4 5 6 7 8 9");
  EXPECT_EQ(error_of(join_lines(l)), "bad.bvh:22: more frames than the 2 declared by 'Frames:'");
}

#if !defined(__SANITIZE_ADDRESS__)  // AddressSanitizer needs more address space than it uses
// Limits the address space to its current size plus 512 MB, parses `text`, and exits with 0 when
// parsing failed (as it must) and 1 otherwise. Runs in a death-test child process.
[[noreturn]] void exit_after_parsing_with_limited_memory(const std::string& text) {
  std::ifstream status("/proc/self/status");
  std::string key;
  long long kb = 0;
  while (status >> key && key != "VmSize:") status.ignore(1 << 12, '\n');
  status >> kb;
  const auto limit = static_cast<rlim_t>(kb + 512 * 1024) * 1024;
  const rlimit rl{limit, limit};
  const bool limited = kb > 0 && setrlimit(RLIMIT_AS, &rl) == 0;
  const bool failed_as_expected = !parse_bvh_text(text, "bad.bvh").ok();
  std::exit(limited && failed_as_expected ? 0 : 1);
}
#endif

// A header that claims two billion frames of a file that has two must fail at once, without
// reserving memory for the claim (2e9 x 9 doubles would be 144 GB). The child process runs with
// its address space limited to what it uses now plus 512 MB, so a large reservation throws.
TEST(BvhReaderErrors, HugeDeclaredFrameCountFailsFastWithoutAllocating) {
  const std::string text = small_bvh_with_line(17, "Frames: 2000000000");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(error_of(text), "bad.bvh:17: 'Frames:' declares 2000000000 frames, but the file has 2");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
#if !defined(__SANITIZE_ADDRESS__)
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(exit_after_parsing_with_limited_memory(text), ::testing::ExitedWithCode(0), "");
#endif
}

// ---- Hostile input: garbage, depth, size ------------------------------------------------------

TEST(BvhReaderErrors, BinaryGarbageIsRejected) {
  EXPECT_EQ(error_of(std::string("\x7f"
                                 "ELF\x02\x01\x01\0\0\0",
                                 10)),
            "bad.bvh:1: expected HIERARCHY at the start of the file, found "
            "'\\x7fELF\\x02\\x01\\x01\\x00\\x00\\x00'");
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::string junk(1 + rng() % 4096, '\0');
    for (char& c : junk) c = static_cast<char>(rng());
    const auto r = parse_bvh_text(junk, "junk.bvh");
    ASSERT_FALSE(r.ok());
    EXPECT_GE(r.error().line, 1);
  }
}

// Every prefix and many single-byte corruptions of a valid file give a result or an error with a
// line inside the file; none crashes or hangs.
TEST(BvhReaderErrors, TruncatedAndCorruptedFilesNeverCrash) {
  const std::string good = join_lines(small_bvh_lines());
  for (size_t n = 0; n < good.size(); ++n) {
    const auto r = parse_bvh_text(std::string_view(good).substr(0, n), "cut.bvh");
    if (r.ok()) continue;
    EXPECT_GE(r.error().line, 1);
    EXPECT_LE(r.error().line, 20);
  }
  std::mt19937 rng(11);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string bad = good;
    bad[rng() % bad.size()] = static_cast<char>(rng());
    const auto r = parse_bvh_text(bad, "flip.bvh");
    if (r.ok()) {
      EXPECT_EQ(problem_of(validate_skeleton(r->skeleton)), "");
    } else {
      EXPECT_GE(r.error().line, 1);
    }
  }
}

std::string nested_file(int depth) {
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int i = 1; i < depth; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  for (int i = 1; i < depth; ++i) text += "}\n";
  return text + "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0\n";
}

TEST(BvhReaderErrors, NestingDepthIsCapped) {
  const auto ok = parse_bvh_text(nested_file(1024), "deep.bvh");
  ASSERT_TRUE(ok.ok()) << ok.error().what();
  EXPECT_EQ(ok->skeleton.joint_count(), 1024);
  EXPECT_EQ(ok->skeleton.parents[1023], 1022);
  // Joint 1025 is declared on line 6 + 3 * 1023.
  EXPECT_EQ(error_of(nested_file(1025)), "bad.bvh:" + std::to_string(6 + 3 * 1023) +
                                             ": joints are nested more than 1024 levels deep");
  // Far deeper input fails just as well (the parser does not recurse).
  std::string absurd = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n";
  for (int i = 0; i < 200000; ++i) absurd += "JOINT j" + std::to_string(i) + "{\n";
  EXPECT_NE(error_of(absurd).find("nested more than 1024 levels deep"), std::string::npos);
}

std::string flat_file(int joints) {
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int i = 1; i < joints; ++i) text += "JOINT j" + std::to_string(i) + " { OFFSET 0 1 0 }\n";
  return text + "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0\n";
}

TEST(BvhReaderErrors, JointCountIsCapped) {
  const auto ok = parse_bvh_text(flat_file(10000), "many.bvh");
  ASSERT_TRUE(ok.ok()) << ok.error().what();
  EXPECT_EQ(ok->skeleton.joint_count(), 10000);
  EXPECT_EQ(error_of(flat_file(10001)), "bad.bvh:10005: more than 10000 joints");
}

// ---- BvhFile -> Motion --------------------------------------------------------------------------

Eigen::Matrix3d rx(double d) {
  const double c = std::cos(deg_to_rad(d)), s = std::sin(deg_to_rad(d));
  return (Eigen::Matrix3d() << 1, 0, 0, 0, c, -s, 0, s, c).finished();
}
Eigen::Matrix3d ry(double d) {
  const double c = std::cos(deg_to_rad(d)), s = std::sin(deg_to_rad(d));
  return (Eigen::Matrix3d() << c, 0, s, 0, 1, 0, -s, 0, c).finished();
}
Eigen::Matrix3d rz(double d) {
  const double c = std::cos(deg_to_rad(d)), s = std::sin(deg_to_rad(d));
  return (Eigen::Matrix3d() << c, -s, 0, s, c, 0, 0, 0, 1).finished();
}

TEST(BvhMotion, ComposesRotationsInEachJointsChannelOrder) {
  const auto m = parse_bvh(join_lines(small_bvh_lines()), "ok.bvh");
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(problem_of(validate_motion(*m)), "");
  // Root: Zrotation 10, Xrotation 20, Yrotation 30. Chest: Zrotation 5, Yrotation 6, Xrotation 7.
  EXPECT_LT((m->rotation(0, 0).toRotationMatrix() - rz(10) * rx(20) * ry(30)).norm(), 1e-12);
  EXPECT_LT((m->rotation(0, 1).toRotationMatrix() - rz(5) * ry(6) * rx(7)).norm(), 1e-12);
  EXPECT_LT((m->rotation(1, 1).toRotationMatrix() - rz(-5) * ry(-6) * rx(-7)).norm(), 1e-12);
  EXPECT_EQ(m->root_positions[0], Vec3(1, 2, 3));
  EXPECT_EQ(m->root_positions[1], Vec3(-1, -2, -3));
  EXPECT_TRUE(m->translations.empty());
  EXPECT_EQ(m->frame_time, 1.0 / 30.0);
  EXPECT_EQ(m->frame_count, 2);
}

TEST(BvhMotion, PositionChannelsReplaceOnlyTheirOffsetComponents) {
  auto l = small_bvh_lines();
  l[3] = "\tOFFSET 7 8 9";
  l[4] = "\tCHANNELS 4 Yposition Zrotation Xrotation Yrotation";
  l[8] = "\t\tCHANNELS 5 Zposition Xposition Zrotation Yrotation Xrotation";
  l[18] = "100 0 0 0 -50 60 1 2 3";
  l[19] = "200 0 0 0 -70 80 1 2 3";
  const auto m = parse_bvh(join_lines(l), "pos.bvh");
  ASSERT_TRUE(m.ok()) << m.error().what();
  EXPECT_EQ(m->root_positions[0], Vec3(7, 100, 9));
  EXPECT_EQ(m->root_positions[1], Vec3(7, 200, 9));
  ASSERT_EQ(m->translations.size(), 4u);
  EXPECT_EQ(m->translations[0], Vec3(7, 8, 9));      // root entry holds its offset
  EXPECT_EQ(m->translations[1], Vec3(60, 10, -50));  // Chest: X and Z replaced, Y from OFFSET
  EXPECT_EQ(m->local_translation(1, 1), Vec3(80, 10, -70));
  EXPECT_LT((m->rotation(0, 1).toRotationMatrix() - rz(1) * ry(2) * rx(3)).norm(), 1e-12);
}

TEST(BvhMotion, RejectsInconsistentHandBuiltFiles) {
  BvhFile f = *parse_bvh_text(join_lines(small_bvh_lines()), "ok.bvh");
  BvhFile short_values = f;
  short_values.values.pop_back();
  EXPECT_EQ(motion_from_bvh(short_values, "x.bvh").error().what(),
            "x.bvh: the number of values is not frame_count x channel_count");
  BvhFile bad_count = f;
  bad_count.channel_count = 8;
  EXPECT_EQ(motion_from_bvh(bad_count, "x.bvh").error().what(),
            "x.bvh: channel_count does not match the joints' channel layouts");
  BvhFile bad_time = f;
  bad_time.frame_time = 0.0;
  EXPECT_EQ(motion_from_bvh(bad_time, "x.bvh").error().what(),
            "x.bvh: frame time must be positive");
  BvhFile nan_value = f;
  nan_value.values[4] = std::nan("");
  EXPECT_EQ(motion_from_bvh(nan_value, "x.bvh").error().what(), "x.bvh: non-finite channel value");
  BvhFile dup = f;
  dup.skeleton.names[1] = "Hips";
  EXPECT_EQ(motion_from_bvh(dup, "x.bvh").error().what(), "x.bvh: joint name 'Hips' is used twice");
}

TEST(BvhMotion, LoadBvhNamesThePathOnErrors) {
  const auto dir = testing::temp_dir("bvh-load");
  const std::string missing = (dir / "missing.bvh").string();
  EXPECT_EQ(load_bvh(missing).error().what(),
            missing + ": cannot open file: No such file or directory");
  const std::string bad = (dir / "bad.bvh").string();
  std::ofstream(bad) << small_bvh_with_line(8, "\t\tOFFSET 0 10");
  EXPECT_EQ(load_bvh(bad).error().what(), bad + ":8: expected 3 numbers after OFFSET, found 2");
}

}  // namespace
}  // namespace kosei
