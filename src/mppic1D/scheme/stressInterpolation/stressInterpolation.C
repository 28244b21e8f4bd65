/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox
   \\    /   O peration     |
    \\  /    A nd           | mppicDenseFoam: 1D MP-PIC for dense
     \\/     M anipulation  | particulate flows (Andrews & O'Rourke 1996)
-------------------------------------------------------------------------------
License
    This file is part of mppicDenseFoam, built on OpenFOAM.

    mppicDenseFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version. See <http://www.gnu.org/licenses/>.

Description
    Stress interpolation of the parcel force (stressInterpolation.H).

\*---------------------------------------------------------------------------*/

#include "stressInterpolation.H"
#include "checkedRead.H"

// * * * * * * * * * * * * * * * Static Data  * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::mppic1D::stressInterpolation::method>
Foam::mppic1D::stressInterpolation::methodNames
({
    { method::face, "face" },
    { method::sparse, "sparse" },
    { method::linear, "linear" },
    { method::filtered, "filtered" },
    { method::conservative, "conservative" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::mppic1D::stressInterpolation::method
Foam::mppic1D::stressInterpolation::read(const dictionary& dict)
{
    const word name =
        dict.getOrDefault<word>("stressInterpolation", "conservative");
    if (!methodNames.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "stressInterpolation " << name << " in " << dict.name()
            << " is not one of " << methodNames.sortedToc() << nl
            << exit(FatalIOError);
    }
    return methodNames.get(name);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mppic1D::stressInterpolation::stressInterpolation
(
    const dictionary& cloudDict
)
:
    dictPath_(cloudDict.name()),
    method_(read(cloudDict)),
    filterResponse_(1),
    selfForceCap_(0),
    narrowWeight_(1),
    diluteRange_{1, 1},
    streamingResponse_(1),
    streamingRange_{GREAT, GREAT}
{
    if (method_ == method::filtered)
    {
        const dictionary coeffs(cloudDict.subOrEmptyDict("filteredCoeffs"));
        checkKeywords(coeffs, {"filterResponse", "selfForceCap"});
        filterResponse_ =
            getInRangeOrDefault(coeffs, "filterResponse", 0.1, 0, 1);
        selfForceCap_ =
            getInRangeOrDefault(coeffs, "selfForceCap", 0.9, 0, 1000);
    }
    if (method_ == method::conservative)
    {
        const dictionary coeffs
        (
            cloudDict.subOrEmptyDict("conservativeCoeffs")
        );
        checkKeywords
        (
            coeffs,
            {
                "narrowWeight", "diluteBelow", "denseAbove", "filterResponse",
                "streamingResponse", "streamingBelow", "streamingAbove"
            }
        );
        filterResponse_ =
            getInRangeOrDefault(coeffs, "filterResponse", 0.9, 0, 1);
        streamingResponse_ =
            getInRangeOrDefault(coeffs, "streamingResponse", 0.1, 0, 1);
        narrowWeight_ =
            getInRangeOrDefault(coeffs, "narrowWeight", 0.5, 0, 1);
        diluteRange_[0] =
            getInRangeOrDefault(coeffs, "diluteBelow", 0.02, 0, 1);
        diluteRange_[1] =
            getInRangeOrDefault(coeffs, "denseAbove", 0.1, 0, 1);
        streamingRange_[0] =
            getInRangeOrDefault(coeffs, "streamingBelow", 0.1, 0, GREAT);
        streamingRange_[1] =
            getInRangeOrDefault(coeffs, "streamingAbove", 0.2, 0, GREAT);
        // Each range's upper end above its lower one
        auto ordered = [&coeffs](const scalar r[2], const char* lo, const char* hi)
        {
            if (!(r[1] > r[0]))
            {
                FatalIOErrorInFunction(coeffs)
                    << hi << " " << r[1] << " in " << coeffs.name()
                    << " must be above " << lo << " " << r[0] << nl
                    << exit(FatalIOError);
            }
        };
        ordered(diluteRange_, "diluteBelow", "denseAbove");
        ordered(streamingRange_, "streamingBelow", "streamingAbove");
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::mppic1D::stressInterpolation::interpolate
(
    const columnMesh& column,
    const scalarField& thetaF,
    const scalarField& theta,
    const scalarField& tauTilde,
    const scalar rhoS,
    parcelForcing& forcing
) const
{
    // doc/scheme.md section 5.2. The paper's force on a parcel in segment
    // k is the stress gradient across face k alone. Where segments
    // alternate full and empty the cells either side of an empty one are
    // not coupled, and a bed can come to rest held up by a saw-tooth
    // stress (Ps 500: wall theta 0.31 for 0.44), or a fine grid cluster
    // into every other segment. Here the stress acceleration is also
    // interpolated between the segments' midpoints, towards an empty
    // neighbour taking that segment's gradient over the mean theta of its
    // two cells; with sparse only towards a neighbour holding less than
    // half the own segment's particles, by 1 - 2 theta_f(neighbour)/
    // theta_f(own), so that evenly filled segments (a bed) keep the
    // paper's force. The blend is explicit (the grid solve does not
    // foresee it): at a stiff bed top it keeps some parcels moving
    // (problem 8: 27 of 500 at up to 2 mm/s at 60 s, where the face force
    // rests; a factor 1 - theta_f ratio would leave 419 moving)
    const label N = column.nCells();
    const scalarField& h = column.h();
    scalarField accT(N + 1, Zero);
    for (label k = 1; k < N; ++k)
    {
        const scalar th =
            thetaF[k] > 0 ? thetaF[k] : 0.5*(theta[k - 1] + theta[k]);
        if (th > 0)
        {
            accT[k] = -(tauTilde[k] - tauTilde[k - 1])/(h[k]*th*rhoS);
        }
    }
    accT[0] = accT[1];
    accT[N] = accT[N - 1];

    forcing.zeroInterpolation(N + 1);
    scalarField& accLo = forcing.accLo;
    scalarField& accHi = forcing.accHi;
    const bool linear = method_ == method::linear;
    for (label k = 1; k < N; ++k)
    {
        if (!(thetaF[k] > 0)) continue;
        const scalar fLo =
            linear ? 1 : max(scalar(0), 1 - 2*thetaF[k - 1]/thetaF[k]);
        const scalar fHi =
            linear ? 1 : max(scalar(0), 1 - 2*thetaF[k + 1]/thetaF[k]);
        accLo[k] = fLo*(accT[k - 1] - accT[k]);
        accHi[k] = fHi*(accT[k + 1] - accT[k]);
    }
    forcing.interpolated = true;
}


void Foam::mppic1D::stressInterpolation::responses
(
    const columnMesh& column,
    const parcelSums& sums,
    const scalar dt,
    scalarField& response
) const
{
    // doc/scheme.md 5.2.3. A parcel settling through a cell checkerboard of
    // stress meets a force that jumps at every cell centre and takes its
    // drag relaxation time 1/D to follow it, travelling l = |v|/D
    // meanwhile: where l is a good part of a segment (fine grids), the
    // density each segment passes on lags towards its lower end, the cell
    // that is denser already, and the checkerboard grows unless the filter
    // spreads the force (g small). Beds, at rest or slow, keep g close to
    // 1: a single cell's compression is resisted nearly as by the face
    // force. From the segment's sums: R = sum vol b, Dr = sum vol D b,
    // Dv = sum vol D b v, so that |v|_D/D_R = |Dv| R/Dr^2 and dt D_R =
    // dt Dr/R; where dt D >= 1 the backward-Euler step damps the mode
    // itself (measured, 5.2.3), and the share fades out from dt D = 1/2
    const label N = column.nCells();
    const scalarField& h = column.h();
    const scalarField& R = sums.volumeB;
    const scalarField& Dr = sums.volumeDB;
    const scalarField& Dv = sums.momentumDB;
    const scalar lo = streamingRange_[0], hi = streamingRange_[1];
    response.setSize(N + 1);
    response = filterResponse_;
    for (label k = 1; k < N; ++k)
    {
        if (!(Dr[k] > 0) || !(R[k] > 0)) continue;
        const scalar lh = mag(Dv[k])*R[k]/(Dr[k]*Dr[k]*h[k]);
        const scalar dtD = dt*Dr[k]/R[k];
        const scalar share =
            min(max((lh - lo)/(hi - lo), scalar(0)), scalar(1))
           *min(max(2*(1 - dtD), scalar(0)), scalar(1));
        response[k] += (streamingResponse_ - filterResponse_)*share;
    }
}


void Foam::mppic1D::stressInterpolation::faceShares
(
    const label N,
    const parcelSums& sums,
    const scalarField& theta,
    const scalarField& response,
    List<FixedList<scalar, 3>>& shareV,
    List<FixedList<scalar, 3>>& shareB
) const
{
    // The filtered weights times the segment's sums, blended by the dilute
    // share s_k with the sums of each parcel's own weights
    // (parcelForcing::faceWeights). A share beyond face 1 or N-1 goes to
    // that face
    shareV.setSize(N + 1);
    shareB.setSize(N + 1);
    for (label k = 0; k <= N; ++k)
    {
        shareV[k] = Zero;
        shareB[k] = Zero;
    }
    const scalarField& volume = sums.volume;
    const scalarField& volumeB = sums.volumeB;
    for (label k = 1; k < N; ++k)
    {
        scalar sV[3], sB[3];
        const scalar g = response[k];
        const scalar w3[3] = {0.25*(1 - g), 0.5*(1 + g), 0.25*(1 - g)};
        for (label o = 0; o < 3; ++o)
        {
            sV[o] = w3[o]*volume[k];
            sB[o] = w3[o]*volumeB[k];
        }
        // The dilute share s_k of the position-dependent weights
        const scalar sk = diluteShare(max(theta[k - 1], theta[k]));
        const scalar vLo = sums.volumeLo[k], vHi = sums.volumeHi[k];
        const scalar bLo = sums.volumeBLo[k], bHi = sums.volumeBHi[k];
        const scalar pV[3] = {vLo, volume[k] - vLo - vHi, vHi};
        const scalar pB[3] = {bLo, volumeB[k] - bLo - bHi, bHi};
        for (label o = 0; o < 3; ++o)
        {
            sV[o] = sk*pV[o] + (1 - sk)*sV[o];
            sB[o] = sk*pB[o] + (1 - sk)*sB[o];
        }
        for (label o = -1; o <= 1; ++o)
        {
            const label j = min(max(k + o, label(1)), N - 1);
            shareV[k][j - k + 1] += sV[o + 1];
            shareB[k][j - k + 1] += sB[o + 1];
        }
    }
}


void Foam::mppic1D::stressInterpolation::addStressForce
(
    const label N,
    const scalarField& aS,
    const scalarField& theta,
    const scalarField& response,
    parcelForcing& forcing
) const
{
    // filtered: segment k's weights, the end half segments 0 and N as
    // segments 1 and N-1
    scalarField& acc = forcing.acc;
    if (method_ != method::conservative)
    {
        for (label k = 0; k <= N; ++k)
        {
            const label kW = min(max(k, label(1)), N - 1);
            scalar w[3];
            segmentWeights(kW, N, w);
            for (label o = -1; o <= 1; ++o)
            {
                if (w[o + 1] > 0) acc[k] += w[o + 1]*aS[kW + o];
            }
        }
        return;
    }

    // conservative (section 5.2.2): a parcel at weight w of segment k feels
    // s_k (lo(w) a_{k-1} + (1 - lo - hi) a_k + hi(w) a_{k+1}) + (1 - s_k)
    // filt_k, piecewise linear in w with its kink at w = 1/2: acc_k holds
    // the value at w = 1/2, and (1/2 - w) accLo_k, (w - 1/2) accHi_k the
    // change either side. The faces beyond 1 and N-1 are those faces (the
    // shares folded onto them)
    const scalar beta = narrowWeight_;
    forcing.zeroInterpolation(N + 1);
    scalarField& accLo = forcing.accLo;
    scalarField& accHi = forcing.accHi;
    auto a = [&](const label j)
    {
        return aS[min(max(j, label(1)), N - 1)];
    };
    scalar lo0, hi0;
    parcelForcing::faceWeights(beta, 0.5, lo0, hi0);
    const scalar wide = 0.5*(1 - beta);
    scalar mid1 = 0, midN1 = 0;
    for (label k = 1; k < N; ++k)
    {
        // The filtered force of segment k (weights of its response)
        scalar w[3];
        segmentWeights(k, N, w, response[k]);
        scalar filt = 0;
        for (label o = -1; o <= 1; ++o)
        {
            if (w[o + 1] > 0) filt += w[o + 1]*aS[k + o];
        }
        const scalar aL = a(k - 1), aK = a(k), aH = a(k + 1);
        const scalar sk = diluteShare(max(theta[k - 1], theta[k]));
        const scalar mid =
            sk*(lo0*aL + (1 - lo0 - hi0)*aK + hi0*aH) + (1 - sk)*filt;
        // d/dw of the weights: below 1/2 lo' = -(beta + wide), hi' = wide;
        // above lo' = -wide, hi' = beta + wide (wide = (1 - beta)/2)
        accLo[k] = sk*((beta + wide)*(aL - aK) - wide*(aH - aK));
        accHi[k] = sk*((beta + wide)*(aH - aK) - wide*(aL - aK));
        acc[k] += mid;
        if (k == 1) mid1 = mid;
        if (k == N - 1) midN1 = mid;
    }
    // The end half segments: their parcels deposit into the end cell
    // alone, wherever they are; they take segment 1's force at w = 0 and
    // segment N-1's at w = 1 (continuous at the end cells' centres)
    acc[0] += mid1 + 0.5*accLo[1];
    acc[N] += midN1 + 0.5*accHi[N - 1];
    forcing.interpolated = true;
}


void Foam::mppic1D::stressInterpolation::inverseThetaStar
(
    const columnMesh& column,
    const scalarField& segmentVolume,
    const List<FixedList<scalar, 3>>& shareV,
    const scalarField& thetaTilde,
    const scalarField& rhoGPadded,
    const scalar G0,
    const scalar rhoS,
    const scalar gx,
    scalarField& inv
) const
{
    // doc/scheme.md section 5.2.1.
    // theta_W,j = sum_k w_{j-k}(k) V_k/(A h_j), the parcels' deposit on
    // face j through the weights they feel: over theta_W the parcel force
    // conserves momentum, and a lone parcel feels none of its own.
    // theta^_j = (theta_{j-1} + theta_j)/2 at x~: over theta^ a lone
    // parcel at weight w in its segment feels -(1+g) G (2w-1)/(rho_s h),
    // its own deposit holding it, as on a bed; alone in the dilute limit
    // tau = G0 theta that can exceed its weight less buoyancy g', and it
    // floats. The force is linear in 1/theta*, so the blend
    // 1/theta* = lam/theta^ + (1-lam)/theta_W caps that self-force at
    // c g' with lam = min(1, c g' rho_s h/((1+g) G0))
    const label N = column.nCells();
    const scalarField& h = column.h();
    const scalar A = column.area();
    const scalar g = filterResponse_;
    const scalar c = selfForceCap_;

    scalarField& deposit = deposit_;
    deposit.setSize(N + 1);
    deposit = 0;
    const bool shares = method_ == method::conservative;
    for (label k = 1; k < N; ++k)
    {
        scalar w[3];
        segmentWeights(k, N, w);
        for (label o = -1; o <= 1; ++o)
        {
            if (shares)
            {
                deposit[k + o] += shareV[k][o + 1];
            }
            else if (w[o + 1] > 0)
            {
                deposit[k + o] += w[o + 1]*segmentVolume[k];
            }
        }
    }

    // (Divisors at least 1e-300: a vectorised loop divides in every lane,
    // and 1/0 in a discarded lane would trap with FOAM_SIGFPE)
    const scalar capPerG = c/((1 + g)*max(G0, 1e-300));
    inv.setSize(N + 1);
    inv = 0;
    for (label j = 1; j < N; ++j)
    {
        const scalar thetaW = deposit[j]/(A*h[j]);
        const scalar thetaHat = 0.5*(thetaTilde[j - 1] + thetaTilde[j]);
        const scalar rhoGf = 0.5*(rhoGPadded[j] + rhoGPadded[j + 1]);
        const scalar weight = max(scalar(0), mag(gx)*(1 - rhoGf/rhoS));
        // conservative: theta_W alone (its force is continuous, so a lone
        // parcel needs no self-force to rest; section 5.2.2)
        const scalar lam =
            method_ == method::conservative ? 0
          : G0 > 0 ? min(scalar(1), capPerG*weight*rhoS*h[j]) : 1;
        inv[j] =
            (thetaHat > 0 ? lam/max(thetaHat, 1e-300) : 0)
          + (thetaW > 0 ? (1 - lam)/max(thetaW, 1e-300) : 0);
    }
}


Foam::label Foam::mppic1D::stressInterpolation::gaps
(
    const columnMesh& column,
    const scalarField& thetaF,
    const scalarField& theta,
    const scalarField& tauTilde,
    const scalar weightPerTheta
)
{
    // An empty segment between two occupied ones across which the stress
    // jumps by more than a tenth of the weight a segment of its cells'
    // mean theta would put on it: with the face force nothing couples the
    // two cells, and the jump holds parcels up that the physics would not
    const label N = column.nCells();
    if (thetaF.size() != N + 1) return 0;
    const scalarField& h = column.h();
    label gaps = 0;
    for (label k = 2; k < N - 1; ++k)
    {
        if (thetaF[k] > 0 || !(thetaF[k - 1] > 0) || !(thetaF[k + 1] > 0))
        {
            continue;
        }
        const scalar weight =
            weightPerTheta*0.5*(theta[k - 1] + theta[k])*h[k];
        if (mag(tauTilde[k] - tauTilde[k - 1]) > 0.1*weight) ++gaps;
    }
    return gaps;
}


void Foam::mppic1D::stressInterpolation::warnGaps
(
    const columnMesh& column,
    const scalarField& thetaF,
    const scalarField& theta,
    const scalarField& tauTilde,
    const scalar weightPerTheta
) const
{
    // One to a few gaps are the single parcels that levitate above a bed
    // top (doc/scheme.md section 7.2); a saw-tooth has many
    if (method_ != method::face) return;
    const label n = gaps(column, thetaF, theta, tauTilde, weightPerTheta);
    if (n >= 5)
    {
        WarningInFunction
            << "At time " << column.mesh().time().timeName() << ", " << n
            << " empty segment(s) between occupied ones carry a solids-stress"
            << " jump: the paper's face force (stressInterpolation face in "
            << dictPath_ << ") leaves the cells either side"
            << " uncoupled, and the particles may rest on a saw-tooth stress"
            << " or cluster into every other segment." << nl
            << "    Set stressInterpolation conservative with dragVoidFraction"
            << " interpolated there (doc/scheme.md section 5.2.2)" << endl;
    }
}


// ************************************************************************* //
