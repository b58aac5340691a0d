// SPDX-License-Identifier: GPL-3.0-or-later
// Layouts that once broke the wall joins, reduced from failing seeds of the random-layout test
// (the seed is in each test's name) to the walls that still reproduced the failure. They cover:
// - collinear points on a wall's face (a notch cut by another wall) whose cap triangulation
//   held a zero-area triangle that a centroid test put on the wrong side (open solids);
// - footprints that came within 1e-16 m of touching themselves, which the slicing of walls with
//   openings paired up wrongly (open solids);
// - a Boolean piece whose hole touched its outer boundary, which went invalid when rounded
//   between two Boolean steps and lost the hole (overlapping footprints, crashes inside CGAL);
// - collinear walls of equal thickness overlapping, and joins with an endpoint 0.2-0.6 mm off;
// - two from seeds beyond the 220 (up to 11000, all of which pass now).
#include "geometry_checks.hpp"

#include <gtest/gtest.h>

using namespace libfloor;
using namespace libfloor::test;

namespace {

Wall withDoorAndWindow(Wall wall, double doorOffset, double windowOffset) {
    Door door;
    door.id = wall.id + "-d";
    door.offset = doorOffset;
    door.width = 0.8;
    wall.doors.push_back(door);
    Window window;
    window.id = wall.id + "-win";
    window.offset = windowOffset;
    window.width = 0.9;
    wall.windows.push_back(window);
    return wall;
}

Wall withDoor(Wall wall, double offset) {
    Door door;
    door.id = wall.id + "-d";
    door.offset = offset;
    door.width = 0.8;
    wall.doors.push_back(door);
    return wall;
}

double footprintArea(const FloorFootprints& footprints, const std::string& wallId) {
    double area = 0.0;
    for (const WallFootprint& footprint : footprints.walls) {
        if (footprint.wallId == wallId) area += polygonArea(footprint.outline);
    }
    return area;
}

// The random-layout test's checks: footprints disjoint, every wall solid closed (up to the
// slice scheme's T-junctions where it has openings), outward, without NaN, and as large as its
// footprints times the height.
void expectSound(const Floor& floor) {
    const FloorFootprints footprints = computeWallFootprints(floor);
    EXPECT_EQ(footprintProblem(footprints), "");
    Building building;
    building.floors.push_back(floor);
    GeometryOptions options;
    options.doorLeaves = false;
    options.windowGlazing = false;
    const BuildingMesh mesh = buildBuildingMesh(building, options);
    for (const MeshPart& part : mesh.parts) {
        SCOPED_TRACE("wall " + part.elementId);
        const Wall* wall = nullptr;
        for (const Wall& w : floor.walls) {
            if (w.id == part.elementId) wall = &w;
        }
        ASSERT_NE(wall, nullptr);
        EXPECT_FALSE(hasNaN(part));
        if (!wall->doors.empty() || !wall->windows.empty()) {
            EXPECT_EQ(closednessProblemWithTJunctions(part), "");
        } else {
            EXPECT_EQ(closednessProblem(part), "");
            const double area = footprintArea(footprints, wall->id);
            EXPECT_NEAR(signedVolume(part), area * 3.0, 1e-9 + 1e-9 * area);
        }
        EXPECT_GT(signedVolume(part), 0.0);
    }
    // Every wall either has a footprint or a diagnostic that names it.
    for (std::size_t i = 0; i < floor.walls.size(); ++i) {
        bool drawn = footprintArea(footprints, floor.walls[i].id) > 0.0;
        for (const Diagnostic& d : footprints.diagnostics) {
            drawn = drawn || (d.elementId == floor.walls[i].id && d.severity != Severity::Info);
        }
        EXPECT_TRUE(drawn) << floor.walls[i].id << " vanished without a diagnostic";
    }
}

}  // namespace

// Collinear points on a face: the cap triangulation must not depend on a rounded centroid.

TEST(JoinRegressions, Seed1009NotchInAThinWall) {
    expectSound(makeFloor({
        makeWall("w3", {1.7198117638635071, 3.0952699272800426}, {2.205024367803003, 2.9123911661683817}, 0.17319889619247991),
        makeWall("w4", {1.5307062774933411, 3.0500726766642594}, {5.4815497911192672, 1.5398675463923588}, 0.11890125694917515),
    }));
}

TEST(JoinRegressions, Seed1016EndpointsAFifthOfAMillimetreApart) {
    expectSound(makeFloor({
        makeWall("w1", {4.0786582579628536, 9.7958563563108694}, {6.0082945774389369, 10.305225337984679}, 0.35632086857222023),
        makeWall("w2", {4.0784860355922481, 9.7959640848689791}, {5.2438278636724727, 6.1088802605810226}, 0.31784901983337477),
        makeWall("w3", {7.7387108914554119, 5.3709528483450413}, {4.2241765589140474, 6.1266241886114967}, 0.37597110372735187),
    }));
}

TEST(JoinRegressions, Seed1060EndInsideAThinWall) {
    expectSound(makeFloor({
        makeWall("w1", {2.6722179578181016, 3.8480310735957373}, {1.6867202620695498, 3.7299119083782832}, 0.099946863681543624),
        makeWall("w4", {2.1375444525656486, 4.891948701345302}, {1.5426911569242518, 3.7441272797838021}, 0.22580125242238869),
    }));
}

TEST(JoinRegressions, Seed1078FourWallsWithAGapOfHalfAMillimetre) {
    expectSound(makeFloor({
        makeWall("w0", {4.0385426599532366, 6.3126179985702038}, {3.9710316865718989, 2.5575633164433347}, 0.16968956419732423),
        makeWall("w1", {3.0593480430543423, 0.15326465666294098}, {3.4117534299140115, 1.9497484388994988}, 0.085968173574656248),
        makeWall("w2", {3.4121791275847295, 1.9496755471064731}, {6.2949942624546349, 4.3894348585969327}, 0.22195246950723235),
        makeWall("w5", {3.9710316865718989, 2.5575633164433347}, {3.9104451508950229, -1.486707627896461}, 0.17987174133304507),
    }));
}

TEST(JoinRegressions, Seed1133FourWallsWithAnEndpointOffByHalfAMillimetre) {
    expectSound(makeFloor({
        makeWall("w1", {3.9906782427550067, 3.8188837132459508}, {4.8431198590529263, 4.8774836593850299}, 0.26112482775934043),
        makeWall("w2", {3.6128756404375544, 3.3586304768864177}, {4.6748822559817329, 4.6524065886473709}, 0.20882240670034663),
        makeWall("w3", {4.8428372439455964, 4.8769398769579499}, {3.1398520508176961, 4.0584000800994469}, 0.32556217435048895),
        makeWall("w4", {4.6748822559817329, 4.6524065886473709}, {2.8351880412415773, 2.3209847303438034}, 0.33246484077535571),
    }));
}

TEST(JoinRegressions, Seed1163CornerNextToAnAlmostCollinearWall) {
    expectSound(makeFloor({
        makeWall("w0", {7.9072981216013432, 2.0860054884105921}, {3.8550049288763599, 0.89658295393294529}, 0.395052530115936),
        makeWall("w1", {3.8557858276431665, 0.89684459588522925}, {1.0137667648155126, -1.5503761308140214}, 0.1714548267191276),
        makeWall("w2", {3.8020571857815884, 0.85057965428056803}, {0.85190994811201781, -1.6897486500821559}, 0.1714548267191276),
        makeWall("w4", {3.8550049288763599, 0.89658295393294529}, {6.9260242057297763, 2.9191304847259785}, 0.12610744715202601),
    }));
}

// Collinear walls of equal thickness: the later wall keeps exactly what the earlier one leaves.

TEST(JoinRegressions, Seed1138CollinearWallAroundAnEarlierOne) {
    const Floor floor = makeFloor({
        makeWall("w0", {4.339227931573987, 6.9755464289337397}, {4.1583854675849485, 7.5273098425143417}, 0.17329983720555903),
        makeWall("w1", {4.4027356035790248, 6.7817799367000289}, {2.8997320098293882, 11.367552410810308}, 0.17329983720555903),
    });
    expectSound(floor);
    // w0 lies inside w1, so together they are exactly w1's rectangle, in three pieces.
    const FloorFootprints footprints = computeWallFootprints(floor);
    EXPECT_EQ(footprints.walls.size(), 3u);
    const Wall& w1 = floor.walls[1];
    EXPECT_NEAR(footprintArea(footprints, "w0") + footprintArea(footprints, "w1"),
                distance(w1.start, w1.end) * w1.thickness, 1e-12);
}

TEST(JoinRegressions, Seed1147CollinearContinuation) {
    expectSound(makeFloor({
        makeWall("w0", {4.6889082621783018, 2.7576895225793123}, {4.9454945331086559, 2.3257402230220956}, 0.12013809506315738),
        makeWall("w3", {4.6087746636456801, 2.8925901609948435}, {6.2033622123090497, 0.20818708584060319}, 0.12013809506315738),
    }));
}

TEST(JoinRegressions, Seed1114OverlappingNearlyParallelWalls) {
    expectSound(makeFloor({
        makeWall("w3", {5.4082868151724774, 1.0723330443775909}, {0.95593931055458814, 0.82892455293495915}, 0.19522758150706071),
        makeWall("w4", {3.8940655042020746, 3.9974252855240389}, {5.9746396390879895, 0.21857401782032859}, 0.29579833055613564),
        makeWall("w5", {6.0088571747740556, 1.0653525610934023}, {5.0757350499449929, 1.0301512916003599}, 0.25616553365252914),
    }));
}

TEST(JoinRegressions, Seed1031ThreeWallsAtOnePoint) {
    expectSound(makeFloor({
        makeWall("w0", {5.7730515599250793, 2.5985507201403379}, {4.7389990303515175, 1.3083075798873773}, 0.31887747393921018),
        makeWall("w1", {4.7389990303515175, 1.3083075798873773}, {7.0126072542358564, 4.5620109668498809}, 0.3074243176612072),
        makeWall("w5", {4.7389990303515175, 1.3083075798873773}, {4.5183954113400473, -0.076192755526210743}, 0.34691831165691839),
    }));
}

// Footprints that nearly touch themselves, in walls with openings.

TEST(JoinRegressions, Seed1019PinchedFootprint) {
    expectSound(makeFloor({
        makeWall("w1", {7.139968875449668, 0.39024925134337135}, {5.4605536678870399, -3.2732009415581294}, 0.12621390859130771),
        makeWall("w2", {6.8634831957081515, -0.2128723068170984}, {11.683208326033178, 0.09872391627955851}, 0.15126594544854016),
        makeWall("w3", {7.2981634954278816, 0.41065622708631727}, {6.3828538252206934, -1.6722204606497462}, 0.30447155525907876),
    }));
}

TEST(JoinRegressions, Seed1161PinchedFootprint) {
    expectSound(makeFloor({
        makeWall("w0", {0.5411642249673605, 6.5638084635138512}, {1.0576881356161743, 7.4936334503230926}, 0.26876862071221697),
        makeWall("w1", {0.87918922830545743, 7.1723070979240902}, {0.38776234591689435, 7.7260053708266794}, 0.10901136585744098),
        makeWall("w2", {0.5411642249673605, 6.5638084635138512}, {1.3698778343259208, 9.3911218965204064}, 0.14648037872975694),
    }));
}

TEST(JoinRegressions, Seed1165PinchedFootprintWithOpenings) {
    expectSound(makeFloor({
        makeWall("w0", {0.48941551893949509, 4.4056465961039066}, {-0.2782955527433868, 7.8838277480663983}, 0.1162602409021929),
        makeWall("w2", {0.25926157468020028, 5.4483788693505462}, {-1.1357196235068658, 1.666731176873363}, 0.37202270328998566),
        withDoorAndWindow(makeWall("w3", {0.48562600800381228, 3.579398927309537}, {-0.34756832567240625, 7.2726441565394175},
                                   0.31009534242330122),
                          0.44188326953889417, 2.7434801395819397),
    }));
}

// Beyond the property test's 220 seeds: features between 1e-9 and 1e-8 m and touching pieces
// of one wall whose common corner was rounded differently, in walls with openings (whose
// closedness is checked geometrically, to 1e-9 m).

TEST(JoinRegressions, Seed5514NearlyCollinearCornerBesideADoor) {
    expectSound(makeFloor({
        makeWall("w0", {4.3983951285481453, 5.2959290184080601}, {0.90606308013430192, 3.2240403761178049}, 0.11984792508883403),
        makeWall("w1", {0.90622001772854277, 3.2246990399320192}, {-2.8594749568190396, 2.7955680592076186}, 0.39695461972150953),
        withDoor(makeWall("w2", {-1.2387581401190384, 2.98026166868154}, {-4.8821277779081917, 2.5650706358513244}, 0.39695461972150953),
                 2.2485433836088169),
    }));
}

TEST(JoinRegressions, Seed4057TouchingPiecesOfOneWall) {
    const Floor floor = makeFloor({
        makeWall("w1", {1.8157425582982289, 3.3158917168335682}, {3.3037885541696816, 1.104040566936523}, 0.30066680781310423),
        makeWall("w2", {3.3037885541696816, 1.104040566936523}, {1.1257226209788511, 4.2832242441596913}, 0.091128624684643),
        withDoor(makeWall("w4", {2.588190811409639, 2.1677144685356389}, {4.1382764216066317, -0.13635318049237011}, 0.30066680781310423),
                 1.4241905620886599),
    });
    expectSound(floor);
    // w4's pieces touch; where they do, they use the very same corner.
    const FloorFootprints footprints = computeWallFootprints(floor);
    std::vector<Vec2> corners;
    for (const WallFootprint& footprint : footprints.walls) {
        if (footprint.wallId == "w4") corners.insert(corners.end(), footprint.outline.begin(), footprint.outline.end());
    }
    for (std::size_t a = 0; a < corners.size(); ++a) {
        for (std::size_t b = a + 1; b < corners.size(); ++b) {
            if (corners[a] != corners[b]) EXPECT_GT(distance(corners[a], corners[b]), 1e-8);
        }
    }
}

// A hole touching the outer boundary of a Boolean piece.

TEST(JoinRegressions, Seed1179HoleTouchingTheOuterBoundary) {
    const Floor floor = makeFloor({
        makeWall("w0", {4.5788208115845919, 2.8906927295029163}, {5.3027162499363536, 5.7463082053124772}, 0.098804764077067384),
        makeWall("w1", {5.3027162499363536, 5.7463082053124772}, {9.9443043162340992, 4.5732511083283738}, 0.34122671654913578),
        makeWall("w2", {4.2424250680189397, 1.5636821690968847}, {5.3199397945963707, 5.8142514718033222}, 0.098804764077067384),
        makeWall("w3", {4.8547939648012051, 3.9793488605978817}, {4.3864384463123178, -0.99808247151415586}, 0.33619758880231532),
        makeWall("w7", {4.8708807573155699, 4.1503106661778126}, {4.721863961743229, 2.566640061236916}, 0.33619758880231532),
    });
    expectSound(floor);
}

TEST(JoinRegressions, Seed1184InvalidPolygonReachedCgal) {
    expectSound(makeFloor({
        makeWall("w0", {1.2005922943353653, 3.8971131723374128}, {1.6751660955549312, 2.8431563548585927}, 0.2202600275864825),
        makeWall("w1", {1.3299778698388134, 3.6097673284774219}, {1.0259532064530847, 7.0492474825392506}, 0.29261727604316551),
        makeWall("w2", {1.5063419471735817, 3.2180893193086395}, {-0.69267101937693765, -1.0162245979656803}, 0.33905319168698045),
        makeWall("w3", {1.3299778698388134, 3.6097673284774219}, {1.0955477874083805, 2.0269538595887369}, 0.06267819314962253),
        makeWall("w4", {1.0955477874083805, 2.0269538595887369}, {1.5272318376940803, 5.7087158669823461}, 0.21300547606078912),
    }));
}

// Whatever is lost is reported, by wall.

TEST(JoinRegressions, CoveredWallIsNamedEvenWhenASliverRemains) {
    // The copy lies inside the first wall except for a hair-thin strip along one face.
    const FloorFootprints fp = computeWallFootprints(
        makeFloor({makeWall("a", {0, 0}, {4, 0}), makeWall("copy", {1, 1e-12}, {3, 1e-12})}), "/floors/1");
    ASSERT_EQ(fp.walls.size(), 1u);
    EXPECT_EQ(fp.walls[0].wallId, "a");
    bool covered = false;
    for (const Diagnostic& d : fp.diagnostics) {
        if (d.code == "wall-covered") {
            covered = true;
            EXPECT_EQ(d.elementId, "copy");
            EXPECT_EQ(d.pointer, "/floors/1/walls/1");
        }
    }
    EXPECT_TRUE(covered);
}
