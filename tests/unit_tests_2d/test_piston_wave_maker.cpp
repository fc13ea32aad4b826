// Linear wave-maker theory for the OWSC tank (h = 0.691 m, T = 2 s, H = 0.2 m): the dispersion
// relation's root and Biesel's piston stroke, against values worked by hand, and the piston's
// velocity and acceleration as the derivatives of its displacement.
#include "piston_wave_maker.h"
#include "wave_height_calibration.h"
#include "bodyfit_error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bodyfit;

TEST(PistonWaveMaker, WaveNumberSolvesTheDispersionRelation)
{
    for (const Real depth : {0.05, 0.691, 50.0})
    {
        const Real omega = M_PI, k = waveNumber(omega, depth, 9.81);
        EXPECT_NEAR(9.81 * k * std::tanh(k * depth), omega * omega, 1e-12);
    }
    // The OWSC tank: k = 1.365 1/m, L = 4.60 m.
    EXPECT_NEAR(waveNumber(M_PI, 0.691, 9.81), 1.365, 0.0005);
    EXPECT_THROW(waveNumber(0.0, 1.0, 9.81), InputError);
    EXPECT_THROW(waveNumber(1.0, -1.0, 9.81), InputError);
}

TEST(PistonWaveMaker, BieselStrokeForTheOwscWave)
{
    PistonWaveMakerSettings settings;
    settings.wave_height = 0.2, settings.period = 2.0, settings.depth = 0.691;
    const PistonWaveMaker maker(settings);
    EXPECT_NEAR(maker.wavelength(), 4.60, 0.005);
    // 2kh = 1.8870: 2 (cosh 2kh - 1) / (sinh 2kh + 2kh) = 4.7511 / 5.1111 = 0.9296, S = H / 0.9296 = 0.2151 m.
    EXPECT_NEAR(maker.heightToStroke(), 0.9296, 0.0002);
    EXPECT_NEAR(maker.stroke(), 0.2151, 0.0001);
    // Shallow water: H / S -> kh, the piston pushes the whole column.
    settings.depth = 0.01;
    EXPECT_NEAR(PistonWaveMaker(settings).heightToStroke() / (waveNumber(M_PI, 0.01, 9.81) * 0.01), 1.0, 1e-3);
}

TEST(PistonWaveMaker, VelocityAndAccelerationAreTheDisplacementsDerivatives)
{
    PistonWaveMakerSettings settings;
    settings.wave_height = 0.2, settings.period = 2.0, settings.depth = 0.691, settings.start = 1.0;
    for (const bool ramp : {false, true})
    {
        settings.ramp = ramp;
        const PistonWaveMaker maker(settings);
        EXPECT_EQ(maker.motion(0.5).displacement[0], 0.0);
        const Real h = 1e-5;
        for (const Real t : {1.3, 2.2, 3.7})
        {
            const RigidMotionState before = maker.motion(t - h), now = maker.motion(t), after = maker.motion(t + h);
            EXPECT_NEAR(now.velocity[0], (after.displacement[0] - before.displacement[0]) / (2 * h), 1e-8);
            EXPECT_NEAR(now.acceleration[0], (after.velocity[0] - before.velocity[0]) / (2 * h), 1e-7);
        }
        // After the ramp, the full amplitude S/2 at a quarter period.
        EXPECT_NEAR(maker.motion(1.0 + 4.5).displacement[0], 0.5 * maker.stroke(), 1e-12);
    }
}

TEST(PistonWaveMaker, TheStrokeGainScalesBieselsStroke)
{
    PistonWaveMakerSettings settings;
    settings.wave_height = 0.2, settings.period = 2.0, settings.depth = 0.691;
    const Real biesel = PistonWaveMaker(settings).stroke();
    settings.stroke_gain = 1.25;
    EXPECT_DOUBLE_EQ(PistonWaveMaker(settings).stroke(), 1.25 * biesel);
    for (const Real bad : {Real(0.0), Real(-1.0), Real(NAN)})
    {
        settings.stroke_gain = bad;
        EXPECT_THROW(PistonWaveMaker{settings}, InputError);
    }
}

TEST(WaveHeightCalibration, FindsTheGainOfASaturatingResponse)
{
    // A tank that loses a fifth of the linear height, and more for steeper waves:
    // h(g) = 0.16 g / (1 + 0.1 (g - 1)); h = 0.2 at g = 0.18 / 0.14 = 1.2857.
    std::vector<Real> asked;
    const auto tank = [&](Real gain) {
        asked.push_back(gain);
        return 0.16 * gain / (1.0 + 0.1 * (gain - 1.0));
    };
    const WaveHeightCalibration c = calibrateWaveHeight(0.2, tank, 0.005);
    ASSERT_TRUE(c.converged);
    EXPECT_EQ(asked.front(), 1.0); // linear theory's stroke first
    EXPECT_EQ(c.runs.size(), asked.size());
    EXPECT_LE(c.runs.size(), 3u); // proportional, then one fitted step
    EXPECT_NEAR(c.runs.back().height, 0.2, 0.2 * 0.005);
    EXPECT_NEAR(c.gain, 0.18 / 0.14, 0.01);
    // Linear theory already right: one run.
    EXPECT_EQ(calibrateWaveHeight(0.2, [](Real gain) { return 0.2 * gain; }).runs.size(), 1u);
}

TEST(WaveHeightCalibration, KeepsItsFootingInANoisyTank)
{
    // A linear tank (0.2 m at g = 1.1841) whose probe reads each run up to 2.5 % off, as the 2-D
    // OWSC's does at dx = 0.04 m. A secant through the last two runs steps from gains 1.17 and
    // 1.23 (read 2.5 % low and on the mark) to 1.20, read 2.5 % high, and through those two, whose
    // heights differ by a twentieth of the true slope, to a gain of 0.3; the fitted ratio does not.
    const std::vector<Real> noise = {0.015, -0.025, 0.0, 0.025, 0.0};
    std::vector<Real> asked;
    const auto tank = [&](Real gain) {
        const Real height = 0.1689 * gain * (1.0 + noise[asked.size() % noise.size()]);
        asked.push_back(gain);
        return height;
    };
    const WaveHeightCalibration c = calibrateWaveHeight(0.2, tank, 0.03, 5);
    ASSERT_TRUE(c.converged);
    EXPECT_LE(c.runs.size(), 3u);
    for (const Real gain : asked)
        EXPECT_TRUE(gain >= 1.0 && gain <= 1.25) << gain;
    EXPECT_NEAR(c.runs.back().height, 0.2, 0.2 * 0.03);
}

TEST(WaveHeightCalibration, RefusesAWaveTheMakerCannotMake)
{
    EXPECT_THROW(calibrateWaveHeight(0.2, [](Real gain) { return 0.01 * gain; }), std::runtime_error);
    EXPECT_THROW(calibrateWaveHeight(0.2, [](Real) { return NAN; }), std::runtime_error);
    EXPECT_THROW(calibrateWaveHeight(0.2, [](Real) { return 0.0; }), std::runtime_error);
    EXPECT_THROW(calibrateWaveHeight(-0.2, [](Real gain) { return gain; }), InputError);
}
