// The coefficients of DOP853 (sim/dop853.h): Dormand & Prince's explicit Runge-Kutta method
// of order 8(5,3) with its 7th-order dense output [Hairer, Norsett, Wanner, Solving ODEs I,
// 2nd ed., Sec. II.5-II.6].
#pragma once

namespace gaitcont::sim {

namespace dop853_detail {

// Coefficients of DOP853, with Hairer's 1-based names (kAij = a_{i,j},
// with an underscore where i and j would run together). Digits as published
// in dop853.f / dop853.c and scipy/integrate/_ivp/dop853_coefficients.py.
// Stages 1..12 are the method, stage 13 is the FSAL evaluation f(t+h, y1),
// stages 14..16 are needed only for the dense output.
struct Tableau {
  static constexpr double kC2 = 0.526001519587677318785587544488e-01;
  static constexpr double kC3 = 0.789002279381515978178381316732e-01;
  static constexpr double kC4 = 0.118350341907227396726757197510e+00;
  static constexpr double kC5 = 0.281649658092772603273242802490e+00;
  static constexpr double kC6 = 0.333333333333333333333333333333e+00;
  static constexpr double kC7 = 0.25e+00;
  static constexpr double kC8 = 0.307692307692307692307692307692e+00;
  static constexpr double kC9 = 0.651282051282051282051282051282e+00;
  static constexpr double kC10 = 0.6e+00;
  static constexpr double kC11 = 0.857142857142857142857142857142e+00;
  static constexpr double kC14 = 0.1e+00;
  static constexpr double kC15 = 0.2e+00;
  static constexpr double kC16 = 0.777777777777777777777777777778e+00;

  // 8th order weights (stages 2..5 have weight zero).
  static constexpr double kB1 = 5.42937341165687622380535766363e-2;
  static constexpr double kB6 = 4.45031289275240888144113950566e0;
  static constexpr double kB7 = 1.89151789931450038304281599044e0;
  static constexpr double kB8 = -5.8012039600105847814672114227e0;
  static constexpr double kB9 = 3.1116436695781989440891606237e-1;
  static constexpr double kB10 = -1.52160949662516078556178806805e-1;
  static constexpr double kB11 = 2.01365400804030348374776537501e-1;
  static constexpr double kB12 = 4.47106157277725905176885569043e-2;

  // 3rd order weights on stages 1, 9, 12 (err3 = sum b k - this).
  static constexpr double kBhh1 = 0.244094488188976377952755905512e+00;
  static constexpr double kBhh2 = 0.733846688281611857341361741547e+00;
  static constexpr double kBhh3 = 0.220588235294117647058823529412e-01;

  // 5th order error estimator, b - bhat5.
  static constexpr double kEr1 = 0.1312004499419488073250102996e-01;
  static constexpr double kEr6 = -0.1225156446376204440720569753e+01;
  static constexpr double kEr7 = -0.4957589496572501915214079952e+00;
  static constexpr double kEr8 = 0.1664377182454986536961530415e+01;
  static constexpr double kEr9 = -0.3503288487499736816886487290e+00;
  static constexpr double kEr10 = 0.3341791187130174790297318841e+00;
  static constexpr double kEr11 = 0.8192320648511571246570742613e-01;
  static constexpr double kEr12 = -0.2235530786388629525884427845e-01;

  static constexpr double kA21 = 5.26001519587677318785587544488e-2;
  static constexpr double kA31 = 1.97250569845378994544595329183e-2;
  static constexpr double kA32 = 5.91751709536136983633785987549e-2;
  static constexpr double kA41 = 2.95875854768068491816892993775e-2;
  static constexpr double kA43 = 8.87627564304205475450678981324e-2;
  static constexpr double kA51 = 2.41365134159266685502369798665e-1;
  static constexpr double kA53 = -8.84549479328286085344864962717e-1;
  static constexpr double kA54 = 9.24834003261792003115737966543e-1;
  static constexpr double kA61 = 3.7037037037037037037037037037e-2;
  static constexpr double kA64 = 1.70828608729473871279604482173e-1;
  static constexpr double kA65 = 1.25467687566822425016691814123e-1;
  static constexpr double kA71 = 3.7109375e-2;
  static constexpr double kA74 = 1.70252211019544039314978060272e-1;
  static constexpr double kA75 = 6.02165389804559606850219397283e-2;
  static constexpr double kA76 = -1.7578125e-2;

  static constexpr double kA81 = 3.70920001185047927108779319836e-2;
  static constexpr double kA84 = 1.70383925712239993810214054705e-1;
  static constexpr double kA85 = 1.07262030446373284651809199168e-1;
  static constexpr double kA86 = -1.53194377486244017527936158236e-2;
  static constexpr double kA87 = 8.27378916381402288758473766002e-3;
  static constexpr double kA91 = 6.24110958716075717114429577812e-1;
  static constexpr double kA94 = -3.36089262944694129406857109825e0;
  static constexpr double kA95 = -8.68219346841726006818189891453e-1;
  static constexpr double kA96 = 2.75920996994467083049415600797e1;
  static constexpr double kA97 = 2.01540675504778934086186788979e1;
  static constexpr double kA98 = -4.34898841810699588477366255144e1;
  static constexpr double kA10_1 = 4.77662536438264365890433908527e-1;
  static constexpr double kA10_4 = -2.48811461997166764192642586468e0;
  static constexpr double kA10_5 = -5.90290826836842996371446475743e-1;
  static constexpr double kA10_6 = 2.12300514481811942347288949897e1;
  static constexpr double kA10_7 = 1.52792336328824235832596922938e1;
  static constexpr double kA10_8 = -3.32882109689848629194453265587e1;
  static constexpr double kA10_9 = -2.03312017085086261358222928593e-2;

  static constexpr double kA11_1 = -9.3714243008598732571704021658e-1;
  static constexpr double kA11_4 = 5.18637242884406370830023853209e0;
  static constexpr double kA11_5 = 1.09143734899672957818500254654e0;
  static constexpr double kA11_6 = -8.14978701074692612513997267357e0;
  static constexpr double kA11_7 = -1.85200656599969598641566180701e1;
  static constexpr double kA11_8 = 2.27394870993505042818970056734e1;
  static constexpr double kA11_9 = 2.49360555267965238987089396762e0;
  static constexpr double kA11_10 = -3.0467644718982195003823669022e0;
  static constexpr double kA12_1 = 2.27331014751653820792359768449e0;
  static constexpr double kA12_4 = -1.05344954667372501984066689879e1;
  static constexpr double kA12_5 = -2.00087205822486249909675718444e0;
  static constexpr double kA12_6 = -1.79589318631187989172765950534e1;
  static constexpr double kA12_7 = 2.79488845294199600508499808837e1;
  static constexpr double kA12_8 = -2.85899827713502369474065508674e0;
  static constexpr double kA12_9 = -8.87285693353062954433549289258e0;
  static constexpr double kA12_10 = 1.23605671757943030647266201528e1;
  static constexpr double kA12_11 = 6.43392746015763530355970484046e-1;

  static constexpr double kA14_1 = 5.61675022830479523392909219681e-2;
  static constexpr double kA14_7 = 2.53500210216624811088794765333e-1;
  static constexpr double kA14_8 = -2.46239037470802489917441475441e-1;
  static constexpr double kA14_9 = -1.24191423263816360469010140626e-1;
  static constexpr double kA14_10 = 1.5329179827876569731206322685e-1;
  static constexpr double kA14_11 = 8.20105229563468988491666602057e-3;
  static constexpr double kA14_12 = 7.56789766054569976138603589584e-3;
  static constexpr double kA14_13 = -8.298e-3;

  static constexpr double kA15_1 = 3.18346481635021405060768473261e-2;
  static constexpr double kA15_6 = 2.83009096723667755288322961402e-2;
  static constexpr double kA15_7 = 5.35419883074385676223797384372e-2;
  static constexpr double kA15_8 = -5.49237485713909884646569340306e-2;
  static constexpr double kA15_11 = -1.08347328697249322858509316994e-4;
  static constexpr double kA15_12 = 3.82571090835658412954920192323e-4;
  static constexpr double kA15_13 = -3.40465008687404560802977114492e-4;
  static constexpr double kA15_14 = 1.41312443674632500278074618366e-1;
  static constexpr double kA16_1 = -4.28896301583791923408573538692e-1;
  static constexpr double kA16_6 = -4.69762141536116384314449447206e0;
  static constexpr double kA16_7 = 7.68342119606259904184240953878e0;
  static constexpr double kA16_8 = 4.06898981839711007970213554331e0;
  static constexpr double kA16_9 = 3.56727187455281109270669543021e-1;
  static constexpr double kA16_13 = -1.39902416515901462129418009734e-3;
  static constexpr double kA16_14 = 2.9475147891527723389556272149e0;
  static constexpr double kA16_15 = -9.15095847217987001081870187138e0;

  // Dense output: the coefficients of rcont5..rcont8 (kDmj = d_{m,j}).
  static constexpr double kD41 = -0.84289382761090128651353491142e+01;
  static constexpr double kD46 = 0.56671495351937776962531783590e+00;
  static constexpr double kD47 = -0.30689499459498916912797304727e+01;
  static constexpr double kD48 = 0.23846676565120698287728149680e+01;
  static constexpr double kD49 = 0.21170345824450282767155149946e+01;
  static constexpr double kD4_10 = -0.87139158377797299206789907490e+00;
  static constexpr double kD4_11 = 0.22404374302607882758541771650e+01;
  static constexpr double kD4_12 = 0.63157877876946881815570249290e+00;
  static constexpr double kD4_13 = -0.88990336451333310820698117400e-01;
  static constexpr double kD4_14 = 0.18148505520854727256656404962e+02;
  static constexpr double kD4_15 = -0.91946323924783554000451984436e+01;
  static constexpr double kD4_16 = -0.44360363875948939664310572000e+01;

  static constexpr double kD51 = 0.10427508642579134603413151009e+02;
  static constexpr double kD56 = 0.24228349177525818288430175319e+03;
  static constexpr double kD57 = 0.16520045171727028198505394887e+03;
  static constexpr double kD58 = -0.37454675472269020279518312152e+03;
  static constexpr double kD59 = -0.22113666853125306036270938578e+02;
  static constexpr double kD5_10 = 0.77334326684722638389603898808e+01;
  static constexpr double kD5_11 = -0.30674084731089398182061213626e+02;
  static constexpr double kD5_12 = -0.93321305264302278729567221706e+01;
  static constexpr double kD5_13 = 0.15697238121770843886131091075e+02;
  static constexpr double kD5_14 = -0.31139403219565177677282850411e+02;
  static constexpr double kD5_15 = -0.93529243588444783865713862664e+01;
  static constexpr double kD5_16 = 0.35816841486394083752465898540e+02;

  static constexpr double kD61 = 0.19985053242002433820987653617e+02;
  static constexpr double kD66 = -0.38703730874935176555105901742e+03;
  static constexpr double kD67 = -0.18917813819516756882830838328e+03;
  static constexpr double kD68 = 0.52780815920542364900561016686e+03;
  static constexpr double kD69 = -0.11573902539959630126141871134e+02;
  static constexpr double kD6_10 = 0.68812326946963000169666922661e+01;
  static constexpr double kD6_11 = -0.10006050966910838403183860980e+01;
  static constexpr double kD6_12 = 0.77771377980534432092869265740e+00;
  static constexpr double kD6_13 = -0.27782057523535084065932004339e+01;
  static constexpr double kD6_14 = -0.60196695231264120758267380846e+02;
  static constexpr double kD6_15 = 0.84320405506677161018159903784e+02;
  static constexpr double kD6_16 = 0.11992291136182789328035130030e+02;

  static constexpr double kD71 = -0.25693933462703749003312586129e+02;
  static constexpr double kD76 = -0.15418974869023643374053993627e+03;
  static constexpr double kD77 = -0.23152937917604549567536039109e+03;
  static constexpr double kD78 = 0.35763911791061412378285349910e+03;
  static constexpr double kD79 = 0.93405324183624310003907691704e+02;
  static constexpr double kD7_10 = -0.37458323136451633156875139351e+02;
  static constexpr double kD7_11 = 0.10409964950896230045147246184e+03;
  static constexpr double kD7_12 = 0.29840293426660503123344363579e+02;
  static constexpr double kD7_13 = -0.43533456590011143754432175058e+02;
  static constexpr double kD7_14 = 0.96324553959188282948394950600e+02;
  static constexpr double kD7_15 = -0.39177261675615439165231486172e+02;
  static constexpr double kD7_16 = -0.14972683625798562581422125276e+03;
};

}  // namespace dop853_detail

}  // namespace gaitcont::sim
