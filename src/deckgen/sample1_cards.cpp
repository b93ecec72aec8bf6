// Sample Problem 1's component cards (decks/sample1.dat, Section 6.1), verbatim: the 4-mode
// flexible car 1.00 and the COMGEN truck 2.00, each from its $COMPO card to its last u-coordinate
// card. A test checks them against decks/sample1.dat byte for byte.
#include "dynalist/deckgen/train_deck.hpp"

namespace dynalist::deckgen {
namespace {

constexpr const char* kSample1CarCards = R"cards( $COMPO COMNAM=1.00,NU=7,NCON=4,NFREE=0,IGEN=1,
 AMASS(1,3)=1082.25,AMASS(3,1)=1082.25,AMASS(2,4)=541.13,
 AMASS(4,2)=541.13,$END
    5    4    0    0    0    0
    1             0.             0.             6.
    2            50.             0.             6.
    3           -50.             0.             6.
    4           41.5             0.             3.
    5          -41.5             0.             3.
    1    1    0    1    1    1    0
    2    1    0    1    1    1    0
    3    1    0    1    1    1    0
    4    1    0    1    1    1    0
    5    1    0    1    1    1    0
    1    0    0    0    0    0    0
    2    0    0    0    0    0    0
    3    0    0    0    0    0    0
    4    0    0    0    0    0    0
    5    0    0    0    0    0    0
    1    1
    2    2
    3    3
    4    4
    1    5          1700.             0.             0.
    1        0.        1.        0.        0.        0.        0.
    2        0.        1.        0.        0.        0.        0.
    3        0.        1.        0.        0.        0.        0.
    4        0.        1.        0.        0.        0.        0.
    5        0.        1.        0.        0.        0.        0.
    2    5      566.66667             0.             0.
    1        0.        0.        0.        0.        0.       .02
    2        0.        1.        0.        0.        0.       .02
    3        0.       -1.        0.        0.        0.       .02
    4        0.       .83        0.        0.        0.       .02
    5        0.      -.83        0.        0.        0.       .02
    3    5           850.         232.45       158916.6
    1        0.        1.        0.        0.        0.        0.
    2        0.        0.        0.        0.        0.  -.031416
    3        0.        0.        0.        0.        0.   .031416
    4        0.    .26387        0.        0.        0.  -.030302
    5        0.    .26387        0.        0.        0.   .030302
    4    5           850.         929.79      2542665.6
    1        0.        0.        0.        0.        0.   .062832
    2        0.        0.        0.        0.        0.  -.062832
    3        0.        0.        0.        0.        0.  -.062832
    4        0.   .509041        0.        0.        0.  -.054082
    5        0.  -.509041        0.        0.        0.  -.054082
    1    0    2    0    0    0    0
    2    0    1    0    0    0    0
    3    0    3    0    0    0    0
    4    0    4    0    0    0    5
    5    0    6    0    0    0    7
)cards";

constexpr const char* kSample1TruckCards = R"cards( $COMPO COMNAM=2.00,NU=8,NCON=8,NFREE=0,IGEN=1,$END
    6    0    1    2    6    3
    1             0.             0.             3.
    2             0.             0.             2.
    3             4.             0.             2.
    4            -4.             0.             2.
    5             4.             0.             0.
    6            -4.             0.             0.
    1    1    0    1    1    1    0
    2    1    0    1    1    1    0
    3    1    0    1    1    1    0
    4    1    0    1    1    1    0
    5    1    0    1    1    1    0
    6    1    0    1    1    1    0
    1    0    1    0    0    0    2
    2    0    5    0    0    0    6
    3    0    0    0    0    0    0
    4    0    0    0    0    0    0
    5    0    3    0    0    0    4
    6    0    7    0    0    0    8
    1    2    2    3    4
    5       5.01.33333333      .025   3.0E+06   4.5E+02
    6       5.01.33333333      .025   3.0E+06   4.5E+02
    1    1    2    0    2       1.75E+04       1.55E+03
    2    1    2    0    6            5E6
    3    3    5    0    2            5E5
    4    3    5    0    6            3E7
    5    4    6    0    2            5E5
    6    4    6    0    6            3E7
    2        0.      250.        0.        0.        0.     2800.
    5        0.       60.        0.        0.        0.      290.
    6        0.       60.        0.        0.        0.      290.
    1    0    1    0    0    0    2
    2    0    5    0    0    0    6
    3    0    0    0    0    0    0
    4    0    0    0    0    0    0
    5    0    3    0    0    0    4
    6    0    7    0    0    0    8
)cards";
}  // namespace

std::string_view sample1_car_cards() { return kSample1CarCards; }
std::string_view sample1_truck_cards() { return kSample1TruckCards; }

}  // namespace dynalist::deckgen
