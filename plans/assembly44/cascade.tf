% Report RR-1441, section 4.4.2: the two-robot assembly cell, as in the  %
% report (CASCADE body). OCR-damaged names are normalised (README.md).   %

% compound tasks declaration %

PLAN BeltA :    SEQ( BeltAinit ,
                     WHENEVER( BeltAFree , BeltAcontrol ) ) .

PLAN BeltB :    SEQ( BeltBinit ,
                     WHENEVER( BeltBFree , BeltBcontrol ) ) .

PLAN LeftHand : LOOP( SEQ( WHEN( LHEmpty , LHinit ) ,
                           WHEN( NOT LHEmpty , LHlocking ) ,
                           WHEN( InPlaceForInsertion , LHinserting ) ,
                           LHunlocking ) ) .

PLAN RobotA :   SEQ( RAinit ,
                     LOOP( SEQ( RAmoveToBeltA ,
                                RAgripOnBeltA ,
                                RAmoveToLH ,
                                WHEN( LHEmpty , RAputOnLH ) ,
                                RAmoveToBeltB ,
                                RAgripOnBeltB ,
                                RAmoveToLH ,
                                WHEN( InPlaceForInsertion , RAinsertInLH ) ) ) ) .

PLAN RobotB :   SEQ( RBinit ,
                     LOOP( SEQ( RBmoveToLH ,
                                WHEN( NOT LHEmpty , RBgripOnLH ) ,
                                RBmoveToInsertPlace ,
                                RBinsertInPlace ) ) ) .

% application %

CASCADE( BeltA ,
         BeltB ,
         RobotA ,
         RobotB ,
         LeftHand ) .

END.
