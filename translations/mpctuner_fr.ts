<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="fr_FR">
<context>
    <name>ConditionStyle</name>
    <message>
        <location filename="../widgets/ConditionStyle.cpp" line="12" />
        <source>admissible</source>
        <translation>admissible</translation>
    </message>
    <message>
        <location filename="../widgets/ConditionStyle.cpp" line="13" />
        <source>numerical failure</source>
        <translation>échec numérique</translation>
    </message>
    <message>
        <location filename="../widgets/ConditionStyle.cpp" line="14" />
        <source>real-time</source>
        <translation>temps réel</translation>
    </message>
    <message>
        <location filename="../widgets/ConditionStyle.cpp" line="15" />
        <source>constraints</source>
        <translation>contraintes</translation>
    </message>
    <message>
        <location filename="../widgets/ConditionStyle.cpp" line="16" />
        <source>contraction</source>
        <translation>contraction</translation>
    </message>
    <message>
        <location filename="../widgets/ConditionStyle.cpp" line="17" />
        <source>does not settle</source>
        <translation>ne se stabilise pas</translation>
    </message>
    <message>
        <source>fast</source>
        <translation type="vanished">rapide</translation>
    </message>
</context>
<context>
    <name>Phrase</name>
    <message>
        <location filename="../widgets/Shown.cpp" line="23" />
        <source> and </source>
        <translation> et </translation>
    </message>
    <message>
        <location filename="../widgets/Shown.cpp" line="24" />
        <source>, </source>
        <translation>, </translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="12" />
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="22" />
        <source>%1%2</source>
        <translation>%1%2</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="23" />
        <source>the study's window T</source>
        <translation>la fenêtre T de l'étude</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="25" />
        <source>at rest (every state moving by at most %1 of its range) for %2</source>
        <translation>au repos (chaque état bouge d'au plus %1 de son étendue) pendant %2</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="33" />
        <source>%1 within %2 of its set-point for %3</source>
        <translation>%1 à moins de %2 de sa consigne pendant %3</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="34" />
        <source>%1 within %2 of their set-points for %3</source>
        <translation>%1 à moins de %2 de leurs consignes pendant %3</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="52" />
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="55" />
        <source>%1: a step of %2 at %3%4</source>
        <translation>%1 : un échelon de %2 à %3%4</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="62" />
        <source>%1: %2 every %3%4</source>
        <translation>%1 : %2 toutes les %3%4</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="80" />
        <source>each solve's control applied at the instant it was computed for (no computation delay)</source>
        <translation>la commande de chaque résolution appliquée à l'instant pour lequel elle a été calculée (sans délai de calcul)</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="84" />
        <source>each solve's control applied at the next updating instant, the controller optimising from the state it predicts there</source>
        <translation>la commande de chaque résolution appliquée à l'instant de mise à jour suivant, le contrôleur optimisant depuis l'état qu'il y prédit</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="88" />
        <source>each solve's control applied at the next updating instant, optimised from the state measured one updating period before</source>
        <translation>la commande de chaque résolution appliquée à l'instant de mise à jour suivant, optimisée depuis l'état mesuré une période de mise à jour plus tôt</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="92" />
        <source>%1, the state measured exactly</source>
        <translation>%1, l'état mesuré exactement</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="100" />
        <source>%1, the state measured with noise (%2)</source>
        <translation>%1, l'état mesuré avec du bruit (%2)</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="104" />
        <source>%1, disturbances the controller does not know (%2; it predicts with their nominal values)</source>
        <translation>%1, des perturbations que le contrôleur ne connaît pas (%2 ; il prédit avec leurs valeurs nominales)</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="115" />
        <source>%1, %2 set-point step (%3, each %4%5 after the one before), the loop settling again after each</source>
        <translation>%1, %2 échelon de consigne (%3, chacun %4%5 après le précédent), la boucle se stabilisant de nouveau après chacun</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="117" />
        <source>%1, %2 set-point steps (%3, each %4%5 after the one before), the loop settling again after each</source>
        <translation>%1, %2 échelons de consigne (%3, chacun %4%5 après le précédent), la boucle se stabilisant de nouveau après chacun</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="135" />
        <source>every solve within dev_acc tau_u (dev_acc = %1), every constraint violation at most c_max = %2, %3</source>
        <translation>chaque résolution en moins de dev_acc tau_u (dev_acc = %1), chaque violation de contrainte d'au plus c_max = %2, %3</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="142" />
        <source>over the paper's window T = %1%2: J_ol(m) &lt;= gamma J_ol(1) with gamma = %3, %4</source>
        <translation>sur la fenêtre de l'article T = %1%2 : J_ol(m) &lt;= gamma J_ol(1) avec gamma = %3, %4</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="149" />
        <source>each closed loop settled by T_max = %1%2 after the start and after every step (%3) and stayed so until the next, its open-loop cost contracting by gamma = %4 over the first %5%2 window after the start and after each set-point step, %6</source>
        <translation>chaque boucle fermée stabilisée avant T_max = %1%2 après le départ et après chaque échelon (%3) et restée ainsi jusqu'au suivant, son coût en boucle ouverte se contractant d'un facteur gamma = %4 sur la première fenêtre de %5%2 après le départ et après chaque échelon de consigne, %6</translation>
    </message>
    <message>
        <location filename="../core/sim/Conditions.cpp" line="159" />
        <source>each closed loop settled by T_max = %1%2 (%3), its open-loop cost contracting by gamma = %4 over every %5%2 window until then, %6</source>
        <translation>chaque boucle fermée stabilisée avant T_max = %1%2 (%3), son coût en boucle ouverte se contractant d'un facteur gamma = %4 sur chaque fenêtre de %5%2 jusque-là, %6</translation>
    </message>
    <message>
        <location filename="../core/design/Certificate.cpp" line="14" />
        <source>conservative</source>
        <translation>prudente</translation>
    </message>
    <message>
        <location filename="../core/design/Certificate.cpp" line="15" />
        <source>exact</source>
        <translation>exacte</translation>
    </message>
    <message>
        <location filename="../core/design/Certificate.cpp" line="16" />
        <source>paper</source>
        <translation>de l'article</translation>
    </message>
    <message>
        <location filename="../core/design/Certificate.cpp" line="18" />
        <source>: every setting that entered phase 2 (the front search certifies several per sigma) and each sigma that gave none</source>
        <translation> : chaque réglage entré en phase 2 (la recherche de front en certifie plusieurs par sigma) et chaque sigma qui n'en a donné aucun</translation>
    </message>
    <message>
        <location filename="../core/design/Certificate.cpp" line="22" />
        <source>every admissible setting passed all %1 scenarios (%2); with confidence %3, its failure probability is &lt;= %4 (%5 bound, N_trials = %6%7, r = %8)</source>
        <translation>chaque réglage admissible a passé les %1 scénarios (%2) ; avec une confiance de %3, sa probabilité d'échec est d'au plus %4 (borne %5, N_trials = %6%7, r = %8)</translation>
    </message>
    <message>
        <location filename="../core/solver/SolverRegistry.cpp" line="25" />
        <source>Ipopt</source>
        <translation>Ipopt</translation>
    </message>
    <message>
        <location filename="../core/solver/SolverRegistry.cpp" line="25" />
        <source>Ipopt (as in the paper)</source>
        <translation>Ipopt (comme l'article)</translation>
    </message>
    <message>
        <location filename="../core/solver/SolverRegistry.cpp" line="27" />
        <source>fast</source>
        <translation>rapide</translation>
    </message>
    <message>
        <location filename="../core/solver/SolverRegistry.cpp" line="27" />
        <source>fast dense solver (thread-safe)</source>
        <translation>solveur dense rapide (sûr en parallèle)</translation>
    </message>
</context>
<context>
    <name>QApplication</name>
    <message>
        <location filename="../app/workbench.cpp" line="46" />
        <source>Real-time NMPC tuning workbench</source>
        <translation>Atelier de réglage de NMPC temps réel</translation>
    </message>
    <message>
        <location filename="../app/workbench.cpp" line="30" />
        <source>Open this project file.</source>
        <translation>Ouvrir ce fichier de projet.</translation>
    </message>
    <message>
        <location filename="../app/workbench.cpp" line="32" />
        <source>Load this problem document.</source>
        <translation>Charger ce document de problème.</translation>
    </message>
    <message>
        <location filename="../app/workbench.cpp" line="34" />
        <source>Show this flow tab (0-3).</source>
        <translation>Afficher cet onglet du flux (0-3).</translation>
    </message>
    <message>
        <location filename="../app/workbench.cpp" line="36" />
        <source>Show this results tab (0-6).</source>
        <translation>Afficher cet onglet de résultats (0-6).</translation>
    </message>
    <message>
        <location filename="../app/workbench.cpp" line="42" />
        <source>The window's size (default 1400x900).</source>
        <translation>La taille de la fenêtre (par défaut 1400x900).</translation>
    </message>
    <message>
        <source>Show this results tab (0-5).</source>
        <translation type="vanished">Afficher cet onglet des résultats (0-5).</translation>
    </message>
    <message>
        <location filename="../app/workbench.cpp" line="38" />
        <source>Compare these two studies of the project.</source>
        <translation>Comparer ces deux études du projet.</translation>
    </message>
    <message>
        <location filename="../app/workbench.cpp" line="40" />
        <source>Save a screenshot of the window and exit.</source>
        <translation>Enregistrer une capture de la fenêtre et quitter.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="407" />
        <source>alpha</source>
        <translation>alpha</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="410" />
        <source>(pi_i - lower) / (upper - lower)</source>
        <translation>(pi_i - borne inf.) / (borne sup. - borne inf.)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="50" />
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="51" />
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>at rest (every state moving by at most %1 of its range) for %2</source>
        <translation type="vanished">au repos (chaque état bouge d'au plus %1 de son étendue) pendant %2</translation>
    </message>
    <message>
        <source> and </source>
        <translation type="vanished"> et </translation>
    </message>
    <message>
        <source>%1 within %2 of its set-point for %3</source>
        <translation type="vanished">%1 à moins de %2 de sa consigne pendant %3</translation>
    </message>
    <message>
        <source>%1 within %2 of their set-points for %3</source>
        <translation type="vanished">%1 à moins de %2 de leurs consignes pendant %3</translation>
    </message>
    <message>
        <source>each closed loop settled by T_max = %1 %2 (%3), its open-loop cost contracting by gamma = %4 over every %5 %2 window until then</source>
        <translation type="vanished">chaque boucle fermée stabilisée avant T_max = %1 %2 (%3), son coût en boucle ouverte se contractant d'un facteur gamma = %4 sur chaque fenêtre de %5 %2 jusque-là</translation>
    </message>
    <message>
        <source>over the window T = %1 %2, J_ol(m) &lt;= gamma J_ol(1) with gamma = %3</source>
        <translation type="vanished">sur la fenêtre T = %1 %2, J_ol(m) &lt;= gamma J_ol(1) avec gamma = %3</translation>
    </message>
    <message>
        <source>each solve's control applied at once (no computation delay)</source>
        <translation type="vanished">la commande de chaque résolution appliquée aussitôt (sans délai de calcul)</translation>
    </message>
    <message>
        <source>each solve's control applied at the next updating instant, the controller optimising from the state it predicts there</source>
        <translation type="vanished">la commande de chaque résolution appliquée à l'instant de mise à jour suivant, le contrôleur optimisant depuis l'état qu'il y prédit</translation>
    </message>
    <message>
        <source>each solve's control applied at the next updating instant, optimised from the state measured before</source>
        <translation type="vanished">la commande de chaque résolution appliquée à l'instant de mise à jour suivant, optimisée depuis l'état mesuré avant</translation>
    </message>
    <message>
        <source>, with the problem's measurement noise, disturbances and set-point steps</source>
        <translation type="vanished">, avec le bruit de mesure, les perturbations et les échelons de consigne du problème</translation>
    </message>
    <message>
        <source>exact binomial</source>
        <translation type="vanished">binomiale exacte</translation>
    </message>
    <message>
        <source>the paper's</source>
        <translation type="vanished">de l'article</translation>
    </message>
    <message>
        <source>conservative</source>
        <translation type="vanished">prudente</translation>
    </message>
    <message>
        <source>every admissible setting passed all %1 scenarios (%2, every solve within dev_acc tau_u (dev_acc = %3), every constraint violation at most c_max = %4, %5); with confidence %6, its failure probability is at most %7 (%8 bound, N_trials = %9, r = %10)</source>
        <translation type="vanished">chaque réglage admissible a passé les %1 scénarios (%2, chaque résolution en moins de dev_acc tau_u (dev_acc = %3), chaque violation de contrainte d'au plus c_max = %4, %5) ; avec une confiance de %6, sa probabilité d'échec est d'au plus %7 (borne %8, N_trials = %9, r = %10)</translation>
    </message>
    <message>
        <source>every admissible setting passed all %1 scenarios (%2, every solve within dev_acc tau_u (dev_acc = %3), every constraint violation at most c_max = %4); with confidence %5, its failure probability is at most %6 (%7 bound, N_trials = %8, r = %9)</source>
        <translation type="vanished">chaque réglage admissible a passé les %1 scénarios (%2, chaque résolution en moins de dev_acc tau_u (dev_acc = %3), chaque violation de contrainte d'au plus c_max = %4) ; avec une confiance de %5, sa probabilité d'échec est d'au plus %6 (borne %7, N_trials = %8, r = %9)</translation>
    </message>
</context>
<context>
    <name>mpct::gui::CandidateModel</name>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="103" />
        <source>Candidate index (sigma drawn in this order; the front's further settings after them)</source>
        <translation>Indice du candidat (sigma tirés dans cet ordre ; les réglages supplémentaires du front ensuite)</translation>
    </message>
    <message>
        <source>admissible: passed every scenario so far; excluded: failed one</source>
        <translation type="vanished">admissible : a réussi tous les scénarios jusqu'ici ; exclu : en a échoué un</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="95" />
        <source>certified</source>
        <translation>certifié</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="95" />
        <source>passed so far</source>
        <translation>réussi jusqu'ici</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="105" />
        <source>certified: passed every scenario of a finished study; passed so far: every scenario of the batches run until now; excluded: failed one; pending: not evaluated yet</source>
        <translation>certifié : a réussi chaque scénario d'une étude terminée ; réussi jusqu'ici : chaque scénario des lots déjà passés ; exclu : en a échoué un ; en attente : pas encore évalué</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="107" />
        <source>How many candidates of the study are this same setting</source>
        <translation>Combien de candidats de l'étude sont ce même réglage</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="108" />
        <source>The NMPC solver the candidate runs</source>
        <translation>Le solveur NMPC qu'utilise le candidat</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="109" />
        <source>Plant sampling periods per controller update</source>
        <translation>Périodes d'échantillonnage du procédé par mise à jour du contrôleur</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="110" />
        <source>Updating period kappa tau, in seconds</source>
        <translation>Période de mise à jour kappa tau, en secondes</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="111" />
        <source>RK4 sub-steps per prediction step (from mu_d)</source>
        <translation>Sous-pas RK4 par pas de prédiction (selon mu_d)</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="112" />
        <source>Prediction steps of tau_u</source>
        <translation>Pas de prédiction de tau_u</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="113" />
        <source>Prediction horizon N_pred tau_u, in seconds</source>
        <translation>Horizon de prédiction N_pred tau_u, en secondes</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="114" />
        <source>Control blocks (degrees of freedom per control)</source>
        <translation>Blocs de commande (degrés de liberté par commande)</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="115" />
        <source>Terminal penalty weight</source>
        <translation>Poids de la pénalité terminale</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="116" />
        <source>Soft-constraint penalty weight</source>
        <translation>Poids de la pénalité des contraintes souples</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="117" />
        <source>Solver iteration limit per update</source>
        <translation>Limite d'itérations du solveur par mise à jour</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="118" />
        <source>alpha_hat: where on the sigma curve the candidate sits (0 cheapest, 1 most precise)</source>
        <translation>alpha_hat : position du candidat sur la courbe sigma (0 le moins coûteux, 1 le plus précis)</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="119" />
        <source>Mean closed-loop cost over the scenarios passed (the problem's stage cost)</source>
        <translation>Coût moyen en boucle fermée sur les scénarios réussis (le coût d'étape du problème)</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="121" />
        <source>Computational load: the worst solve time over its budget (1 = the whole budget; C_RT + 1), the trade-off chart's axis</source>
        <translation>Charge de calcul : le pire temps de résolution rapporté à son budget (1 = tout le budget ; C_RT + 1), l'axe du graphique du compromis</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="123" />
        <source>Worst real-time indicator: solve time / budget - 1 (&lt;= 0 holds)</source>
        <translation>Pire indicateur temps réel : temps de résolution / budget - 1 (tenu si &lt;= 0)</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="124" />
        <source>Worst contraction indicator (&lt;= 0 holds)</source>
        <translation>Pire indicateur de contraction (tenu si &lt;= 0)</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="125" />
        <source>Worst constraint violation max_i max(0, c_i) (&lt;= c_max holds)</source>
        <translation>Pire violation des contraintes max_i max(0, c_i) (tenue si &lt;= c_max)</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="126" />
        <source>Why and where it was excluded</source>
        <translation>Pourquoi et où il a été exclu</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="135" />
        <source>same</source>
        <translation>identiques</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="137" />
        <source>status</source>
        <translation>état</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="139" />
        <source>cost</source>
        <translation>coût</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="141" />
        <source>solver</source>
        <translation>solveur</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="143" />
        <source>load</source>
        <translation>charge</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="145" />
        <source>exclusion reason</source>
        <translation>motif d'exclusion</translation>
    </message>
    <message>
        <source>admissible</source>
        <translation type="vanished">admissible</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="176" />
        <source>excluded</source>
        <translation>exclu</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="176" />
        <source>pending</source>
        <translation>en attente</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="180" />
        <source>x%1</source>
        <translation>x%1</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="182" />
        <source>%1 candidates of this study are this same setting (their sigma reach the same effective pi)</source>
        <translation>%1 candidats de cette étude sont ce même réglage (leurs sigma donnent le même pi effectif)</translation>
    </message>
    <message>
        <location filename="../widgets/CandidateModel.cpp" line="249" />
        <source>%1 in batch %2, scenario %3 (alpha %4)</source>
        <translation>%1 au lot %2, scénario %3 (alpha %4)</translation>
    </message>
</context>
<context>
    <name>mpct::gui::CandidatesView</name>
    <message>
        <location filename="../widgets/CandidatesView.cpp" line="41" />
        <source>all candidates</source>
        <translation>tous les candidats</translation>
    </message>
    <message>
        <source>admissible</source>
        <translation type="vanished">admissible</translation>
    </message>
    <message>
        <location filename="../widgets/CandidatesView.cpp" line="42" />
        <source>admissible (certified, or passed so far)</source>
        <translation>admissibles (certifiés, ou réussis jusqu'ici)</translation>
    </message>
    <message>
        <location filename="../widgets/CandidatesView.cpp" line="43" />
        <source>excluded</source>
        <translation>exclu</translation>
    </message>
    <message>
        <location filename="../widgets/CandidatesView.cpp" line="49" />
        <source>One row per distinct setting</source>
        <translation>Une ligne par réglage distinct</translation>
    </message>
    <message>
        <location filename="../widgets/CandidatesView.cpp" line="51" />
        <source>Several sigma can reach the same setting (the integer components round alike, or every component at its bound): show each once; the column "same" says how many candidates it stands for</source>
        <translation>Plusieurs sigma peuvent donner le même réglage (les composantes entières s'arrondissent pareil, ou chaque composante est à sa borne) : chacun n'est montré qu'une fois ; la colonne « identiques » dit combien de candidats il représente</translation>
    </message>
    <message>
        <location filename="../widgets/CandidatesView.cpp" line="57" />
        <source>Show</source>
        <translation>Afficher</translation>
    </message>
</context>
<context>
    <name>mpct::gui::Charts</name>
    <message>
        <location filename="../widgets/Charts.cpp" line="48" />
        <source>solid</source>
        <translation>plein</translation>
    </message>
    <message>
        <location filename="../widgets/Charts.cpp" line="49" />
        <source>dashed</source>
        <translation>tirets</translation>
    </message>
    <message>
        <location filename="../widgets/Charts.cpp" line="50" />
        <source>dotted</source>
        <translation>pointillés</translation>
    </message>
    <message>
        <location filename="../widgets/Charts.cpp" line="51" />
        <source>dash-dot</source>
        <translation>tiret-point</translation>
    </message>
    <message>
        <location filename="../widgets/Charts.cpp" line="52" />
        <source>dash-dot-dot</source>
        <translation>tiret-point-point</translation>
    </message>
</context>
<context>
    <name>mpct::gui::ExclusionsView</name>
    <message>
        <location filename="../widgets/ExclusionsView.cpp" line="22" />
        <source>Excluded configurations vs batch</source>
        <translation>Configurations exclues par lot</translation>
    </message>
    <message>
        <location filename="../widgets/ExclusionsView.cpp" line="24" />
        <source>Why, per batch</source>
        <translation>Pourquoi, par lot</translation>
    </message>
    <message>
        <location filename="../widgets/ExclusionsView.cpp" line="53" />
        <location filename="../widgets/ExclusionsView.cpp" line="104" />
        <source>batch</source>
        <translation>lot</translation>
    </message>
    <message>
        <location filename="../widgets/ExclusionsView.cpp" line="53" />
        <source>excluded configurations</source>
        <translation>configurations exclues</translation>
    </message>
    <message>
        <location filename="../widgets/ExclusionsView.cpp" line="106" />
        <source>excluded in the batch</source>
        <translation>exclus dans le lot</translation>
    </message>
</context>
<context>
    <name>mpct::gui::ExportDialog</name>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="43" />
        <location filename="../widgets/ExportDialog.cpp" line="118" />
        <location filename="../widgets/ExportDialog.cpp" line="131" />
        <source>Export</source>
        <translation>Exporter</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="46" />
        <source>Chosen setting as JSON</source>
        <translation>Réglage choisi en JSON</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="47" />
        <source>Chosen setting as a C header</source>
        <translation>Réglage choisi en en-tête C</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="48" />
        <source>Admissible settings as CSV</source>
        <translation>Réglages admissibles en CSV</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="49" />
        <source>Per-scenario indicators as CSV</source>
        <translation>Indicateurs par scénario en CSV</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="50" />
        <source>Certified controller as C code (a directory)</source>
        <translation>Contrôleur certifié en code C (un répertoire)</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="53" />
        <source>best admissible</source>
        <translation>meilleur admissible</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="57" />
        <source>Browse...</source>
        <translation>Parcourir...</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="61" />
        <source>Export the controller into</source>
        <translation>Exporter le contrôleur dans</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="66" />
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="67" />
        <source>C header (*.h)</source>
        <translation>En-tête C (*.h)</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="68" />
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="69" />
        <source>Export to</source>
        <translation>Exporter vers</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="77" />
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="78" />
        <source>Candidate</source>
        <translation>Candidat</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="79" />
        <source>File or directory</source>
        <translation>Fichier ou répertoire</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="119" />
        <source>Choose a file (a directory for the controller) to export to.</source>
        <translation>Choisissez un fichier (un répertoire pour le contrôleur) de destination.</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="132" />
        <source>Candidate %1 was certified with %2, which cannot be exported as dependency-free code. Certify it again with the fast solver (a new study of this project, on the same scenarios), then export that?</source>
        <translation>Le candidat %1 a été certifié avec %2, qui ne s'exporte pas en code sans dépendance. Le certifier de nouveau avec le solveur rapide (une nouvelle étude de ce projet, sur les mêmes scénarios), puis exporter celle-ci ?</translation>
    </message>
    <message>
        <source>Candidate %1 was certified with Ipopt, which cannot be exported as dependency-free code. Certify it again with the fast solver (a new study of this project, on the same scenarios), then export that?</source>
        <translation type="vanished">Le candidat %1 a été certifié avec Ipopt, qui ne s'exporte pas en code sans dépendance. Le certifier à nouveau avec le solveur rapide (une nouvelle étude de ce projet, sur les mêmes scénarios), puis exporter celle-ci ?</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="165" />
        <source>The certified controller is in %1 (make there builds it and its replay; see its README.md)</source>
        <translation>Le contrôleur certifié est dans %1 (make y construit le contrôleur et son rejeu ; voir son README.md)</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="167" />
        <source>Exported to %1</source>
        <translation>Exporté vers %1</translation>
    </message>
    <message>
        <source>File</source>
        <translation type="vanished">Fichier</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation type="vanished">Impossible d'écrire %1 : %2</translation>
    </message>
    <message>
        <source>Choose a file to export to.</source>
        <translation type="vanished">Choisissez un fichier de destination.</translation>
    </message>
    <message>
        <location filename="../widgets/ExportDialog.cpp" line="149" />
        <source>Export failed</source>
        <translation>Échec de l'export</translation>
    </message>
</context>
<context>
    <name>mpct::gui::ImportanceView</name>
    <message>
        <location filename="../widgets/ImportanceView.cpp" line="22" />
        <source>What decided this study, component by component</source>
        <translation>Ce qui a décidé cette étude, composante par composante</translation>
    </message>
    <message>
        <location filename="../widgets/ImportanceView.cpp" line="28" />
        <source>&lt;b&gt;Admission&lt;/b&gt;: the admissible settings' mean position minus the excluded ones', a position being where the component lies between its bounds (0 lower, 1 upper; the penalties on a log scale). Positive: admission favours large values; near 0: the component did not decide it. &lt;b&gt;Cost&lt;/b&gt;: Spearman's rank correlation of the component with the cost over the admissible settings (positive: larger values cost more). Both range over [-1, 1]; a missing bar has too few settings.</source>
        <translation>&lt;b&gt;Admission&lt;/b&gt; : position moyenne des réglages admissibles moins celle des exclus, la position étant l'endroit où la composante se situe entre ses bornes (0 basse, 1 haute ; les pénalités en échelle logarithmique). Positive : l'admission favorise les grandes valeurs ; proche de 0 : la composante n'a pas décidé. &lt;b&gt;Coût&lt;/b&gt; : corrélation de rang de Spearman de la composante avec le coût sur les réglages admissibles (positive : les grandes valeurs coûtent plus). Les deux vont de -1 à 1 ; une barre absente a trop peu de réglages.</translation>
    </message>
    <message>
        <location filename="../widgets/ImportanceView.cpp" line="64" />
        <source>admission (admissible - excluded)</source>
        <translation>admission (admissibles - exclus)</translation>
    </message>
    <message>
        <location filename="../widgets/ImportanceView.cpp" line="65" />
        <source>cost (rank correlation)</source>
        <translation>coût (corrélation de rang)</translation>
    </message>
    <message>
        <location filename="../widgets/ImportanceView.cpp" line="88" />
        <source>-1 to 1</source>
        <translation>de -1 à 1</translation>
    </message>
</context>
<context>
    <name>mpct::gui::JobRunner</name>
    <message>
        <location filename="../widgets/JobRunner.cpp" line="48" />
        <location filename="../widgets/JobRunner.cpp" line="123" />
        <source>Study %1</source>
        <translation>Étude %1</translation>
    </message>
    <message>
        <location filename="../widgets/JobRunner.cpp" line="138" />
        <source>Study</source>
        <translation>Étude</translation>
    </message>
    <message>
        <location filename="../widgets/JobRunner.cpp" line="148" />
        <source>Re-certification</source>
        <translation>Re-certification</translation>
    </message>
</context>
<context>
    <name>mpct::gui::MainWindow</name>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="48" />
        <source>1 Problem</source>
        <translation>1 Problème</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="50" />
        <source>2 Search space</source>
        <translation>2 Espace de recherche</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="51" />
        <source>3 Study</source>
        <translation>3 Étude</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="58" />
        <source>4 Results</source>
        <translation>4 Résultats</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="118" />
        <source>Study %1 interrupted; Study &gt; Resume continues it</source>
        <translation>Étude %1 interrompue ; Étude &gt; Reprendre la poursuit</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="119" />
        <source>Study %1 finished</source>
        <translation>Étude %1 terminée</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="126" />
        <source>Study failed</source>
        <translation>Échec de l'étude</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="127" />
        <source>

Everything evaluated so far is in the project file; Study &gt; Resume continues.</source>
        <translation>

Tout ce qui a été évalué est dans le fichier de projet ; Étude &gt; Reprendre poursuit.</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="202" />
        <source>problem valid</source>
        <translation>problème valide</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="202" />
        <source>problem has errors</source>
        <translation>le problème contient des erreurs</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="24" />
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="25" />
        <source>&amp;New project</source>
        <translation>&amp;Nouveau projet</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="36" />
        <source>&amp;Open project...</source>
        <translation>&amp;Ouvrir un projet...</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="268" />
        <location filename="../widgets/MainWindowMenus.cpp" line="38" />
        <source>Open project</source>
        <translation>Ouvrir un projet</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="38" />
        <location filename="../widgets/MainWindowMenus.cpp" line="55" />
        <location filename="../widgets/MainWindowMenus.cpp" line="65" />
        <source>MPC Tuner projects (*.mpcproj)</source>
        <translation>Projets MPC Tuner (*.mpcproj)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="43" />
        <source>Open problem &amp;document...</source>
        <translation>Ouvrir un &amp;document de problème...</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="45" />
        <location filename="../widgets/MainWindowMenus.cpp" line="49" />
        <source>Open problem</source>
        <translation>Ouvrir un problème</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="45" />
        <source>Problem documents (*.toml)</source>
        <translation>Documents de problème (*.toml)</translation>
    </message>
    <message>
        <source>Cannot read %1</source>
        <translation type="vanished">Impossible de lire %1</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="51" />
        <source>Open &amp;recent</source>
        <translation>Projets &amp;récents</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="52" />
        <source>&amp;Save</source>
        <translation>&amp;Enregistrer</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="315" />
        <location filename="../widgets/MainWindowMenus.cpp" line="54" />
        <source>Save project</source>
        <translation>Enregistrer le projet</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="333" />
        <location filename="../widgets/MainWindow.cpp" line="343" />
        <source>Saved %1</source>
        <translation>%1 enregistré</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="63" />
        <source>Save project &amp;as...</source>
        <translation>Enregistrer le projet &amp;sous...</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="45" />
        <source>Studies</source>
        <translation>Études</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="130" />
        <source>This machine has no %1 profile for this problem yet: calibrating it first (once; it is cached), then the study runs</source>
        <translation>Cette machine n'a pas encore de profil %1 pour ce problème : elle est d'abord étalonnée (une fois ; le profil est mis en cache), puis l'étude s'exécute</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="64" />
        <source>Save project as</source>
        <translation>Enregistrer le projet sous</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="70" />
        <source>&amp;Export...</source>
        <translation>E&amp;xporter...</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="523" />
        <source>Export</source>
        <translation>Exporter</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="523" />
        <source>Run or open a finished study first.</source>
        <translation>Lancez ou ouvrez d'abord une étude terminée.</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="74" />
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="95" />
        <source>E&amp;xamples</source>
        <translation>E&amp;xemples</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="97" />
        <source>PVTOL aircraft (paper Sec. V)</source>
        <translation>Avion PVTOL (article, sect. V)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="98" />
        <source>CSTR reactor</source>
        <translation>Réacteur CSTR</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="99" />
        <source>CSTR in hours (control moves, temperature bounds)</source>
        <translation>CSTR en heures (mouvements de commande, bornes de température)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="100" />
        <source>PVTOL as deployed (noise, an unknown force, a set-point step)</source>
        <translation>PVTOL tel que déployé (bruit, une force inconnue, un échelon de consigne)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="101" />
        <source>Cart-pole (an unstable open loop)</source>
        <translation>Pendule sur chariot (une boucle ouverte instable)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="102" />
        <source>Kinematic car (driven to a point)</source>
        <translation>Voiture cinématique (conduite jusqu'à un point)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="103" />
        <source>Furnace (slow, in minutes)</source>
        <translation>Four (lent, en minutes)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="110" />
        <source>&amp;Study</source>
        <translation>É&amp;tude</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="111" />
        <source>&amp;Run</source>
        <translation>&amp;Lancer</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="359" />
        <location filename="../widgets/MainWindow.cpp" line="504" />
        <location filename="../widgets/MainWindowMenus.cpp" line="113" />
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="115" />
        <source>&amp;Cancel</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="117" />
        <source>Resume &amp;interrupted study</source>
        <translation>Reprendre l'étude &amp;interrompue</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="125" />
        <source>&amp;Language</source>
        <translation>&amp;Langue</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="127" />
        <source>System default</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="131" />
        <source>Language</source>
        <translation>Langue</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="132" />
        <source>The language changes the next time the workbench starts.</source>
        <translation>La langue change au prochain démarrage de l'atelier.</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="135" />
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="136" />
        <source>&amp;About</source>
        <translation>À &amp;propos</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="138" />
        <source>About MPC Tuner Workbench</source>
        <translation>À propos de MPC Tuner Workbench</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="139" />
        <source>&lt;b&gt;MPC Tuner Workbench&lt;/b&gt; %1&lt;p&gt;Chooses the implementation parameters of a nonlinear MPC controller (updating period, prediction precision, horizon, control parameterization, penalties, iteration limit) so that it is real-time feasible on a target device, keeps its constraints and contracts, certified over random scenarios.&lt;p&gt;Method: M. Alamir, &lt;i&gt;A real-time NMPC tuning package&lt;/i&gt; (the tractable sigma/alpha algorithm, Sec. III).</source>
        <translation>&lt;b&gt;MPC Tuner Workbench&lt;/b&gt; %1&lt;p&gt;Choisit les paramètres d'implémentation d'un contrôleur MPC non linéaire (période de mise à jour, précision de prédiction, horizon, paramétrisation de la commande, pénalités, limite d'itérations) pour qu'il tienne le temps réel sur une cible, respecte ses contraintes et se contracte, certifié sur des scénarios aléatoires.&lt;p&gt;Méthode : M. Alamir, &lt;i&gt;A real-time NMPC tuning package&lt;/i&gt; (l'algorithme sigma/alpha, sect. III).</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="515" />
        <source>Export the certified controller, a setting or the results</source>
        <translation>Exporter le contrôleur certifié, un réglage ou les résultats</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="516" />
        <source>Export needs a finished study: what an unfinished one holds is not certified (Study &gt; Resume finishes it)</source>
        <translation>L'export demande une étude terminée : ce que contient une étude inachevée n'est pas certifié (Étude &gt; Reprendre la termine)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="536" />
        <source>Simulating candidate %1...</source>
        <translation>Simulation du candidat %1...</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindowMenus.cpp" line="80" />
        <source>Study</source>
        <translation>Étude</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="232" />
        <source>the problem has errors</source>
        <translation>le problème contient des erreurs</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="234" />
        <source>Run the study (F5)</source>
        <translation>Lancer l'étude (F5)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="234" />
        <location filename="../widgets/MainWindow.cpp" line="236" />
        <source>Run is disabled: %1</source>
        <translation>Lancement impossible : %1</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="260" />
        <source>(no project)</source>
        <translation>(pas de projet)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="261" />
        <source>%1 - MPC Tuner Workbench</source>
        <translation>%1 - MPC Tuner Workbench</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="81" />
        <source>Untitled projects with studies from earlier sessions: %1 (File &gt; Open recent)</source>
        <translation>Projets sans nom contenant des études de sessions précédentes : %1 (Fichier &gt; Projets récents)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="272" />
        <source>Opened read-only: %1</source>
        <translation>Ouvert en lecture seule : %1</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="300" />
        <source>Show study</source>
        <translation>Afficher l'étude</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="370" />
        <source>%1: wait for the running job (%2) to finish, or cancel it</source>
        <translation>%1 : attendez la fin de la tâche en cours (%2), ou annulez-la</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="409" />
        <location filename="../widgets/MainWindow.cpp" line="413" />
        <source>Calibrate</source>
        <translation>Étalonner</translation>
    </message>
    <message>
        <source>Calibrating this machine (%1 solver)</source>
        <translation type="vanished">Étalonnage de cette machine (solveur %1)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="547" />
        <source>Simulating candidate %1 for %2 %3...</source>
        <translation>Simulation du candidat %1 sur %2 %3...</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="548" />
        <source>Simulating %1 candidates for %2 %3...</source>
        <translation>Simulation de %1 candidats sur %2 %3...</translation>
    </message>
    <message>
        <source>Simulating for %1 %2</source>
        <translation type="vanished">Simulation sur %1 %2</translation>
    </message>
    <message>
        <source>Simulating candidate %1 for %2 s...</source>
        <translation type="vanished">Simulation du candidat %1 sur %2 s...</translation>
    </message>
    <message>
        <source>Simulating %1 candidates for %2 s...</source>
        <translation type="vanished">Simulation de %1 candidats sur %2 s...</translation>
    </message>
    <message>
        <source>This machine has no profile for this problem yet: calibrating it first (once; it is cached), then the study runs</source>
        <translation type="vanished">Cette machine n'a pas encore de profil pour ce problème : étalonnage d'abord (une fois ; il est mis en cache), puis l'étude démarre</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="417" />
        <source>Calibrating this machine...</source>
        <translation>Étalonnage de cette machine...</translation>
    </message>
    <message>
        <source>Calibration cancelled</source>
        <translation type="vanished">Étalonnage annulé</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="176" />
        <source>Calibration failed: %1</source>
        <translation>Échec de l'étalonnage : %1</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="423" />
        <source>This machine's %1 profile: worst solve predicted within %2 % (p95), margin %3; %4</source>
        <translation>Profil %1 de cette machine : pire résolution prédite à %2 % près (p95), marge %3 ; %4</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="427" />
        <source>not cached</source>
        <translation>non mis en cache</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="427" />
        <source>cached in %1</source>
        <translation>en cache dans %1</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="164" />
        <source>The longer closed loops are drawn over the stored ones</source>
        <translation>Les boucles fermées plus longues sont tracées par-dessus celles enregistrées</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="152" />
        <location filename="../widgets/MainWindow.cpp" line="167" />
        <source>Simulation cancelled</source>
        <translation>Simulation annulée</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="167" />
        <source>Simulation failed: %1</source>
        <translation>Échec de la simulation : %1</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="175" />
        <source>Calibration cancelled; nothing was stored</source>
        <translation>Étalonnage annulé ; rien n'a été enregistré</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="125" />
        <location filename="../widgets/MainWindow.cpp" line="461" />
        <location filename="../widgets/MainWindow.cpp" line="468" />
        <source>Re-certify</source>
        <translation>Recertifier</translation>
    </message>
    <message>
        <source>The study modelled its device; this machine has no profile for the fast solver yet: calibrate it first (Study &gt; Target device &gt; Calibrate).</source>
        <translation type="vanished">L'étude modélisait son matériel ; cette machine n'a pas encore de profil pour le solveur rapide : étalonnez-la d'abord (Étude &gt; Matériel cible &gt; Étalonner).</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="505" />
        <source>running</source>
        <translation>en cours</translation>
    </message>
    <message>
        <source>Simulating candidate %1</source>
        <translation type="vanished">Simulation du candidat %1</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="542" />
        <source>Simulate for longer</source>
        <translation>Simuler plus longtemps</translation>
    </message>
    <message>
        <source>Simulating for %1 s</source>
        <translation type="vanished">Simulation sur %1 s</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="560" />
        <location filename="../widgets/MainWindow.cpp" line="574" />
        <source>Quit</source>
        <translation>Quitter</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="560" />
        <source>The problem has changes that are not in the project. Save them first?</source>
        <translation>Le problème a des modifications absentes du projet. Les enregistrer d'abord ?</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="575" />
        <source>%1 is running. Cancel it and quit? (Everything finished is in the project file; a study resumes.)</source>
        <translation>%1 est en cours. L'annuler et quitter ? (Tout ce qui est terminé est dans le fichier de projet ; une étude reprend.)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="362" />
        <source>idle</source>
        <translation>inactif</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="125" />
        <location filename="../widgets/MainWindow.cpp" line="376" />
        <location filename="../widgets/MainWindow.cpp" line="381" />
        <location filename="../widgets/MainWindow.cpp" line="397" />
        <location filename="../widgets/MainWindow.cpp" line="399" />
        <source>Run study</source>
        <translation>Lancer l'étude</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="381" />
        <location filename="../widgets/MainWindow.cpp" line="413" />
        <source>The problem has errors; they are listed under the editor.</source>
        <translation>Le problème contient des erreurs ; elles sont listées sous l'éditeur.</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="434" />
        <location filename="../widgets/MainWindow.cpp" line="442" />
        <location filename="../widgets/MainWindow.cpp" line="448" />
        <location filename="../widgets/MainWindow.cpp" line="453" />
        <source>Resume study</source>
        <translation>Reprendre l'étude</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="482" />
        <source>This study may run up to %1 closed loops (%2 candidates, %3 x %4 scenarios), hours to days of computing. Run it?</source>
        <translation>Cette étude peut simuler jusqu'à %1 boucles fermées (%2 candidats, %3 x %4 scénarios), des heures à des jours de calcul. La lancer ?</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="489" />
        <source> (not run)</source>
        <translation> (non exécutée)</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="504" />
        <source>Res&amp;ume</source>
        <translation>Rep&amp;rendre</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="505" />
        <source>paused</source>
        <translation>en pause</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="154" />
        <location filename="../widgets/MainWindow.cpp" line="534" />
        <source>Simulate</source>
        <translation>Simuler</translation>
    </message>
    <message>
        <source>Simulating candidate %1 on %2 scenarios...</source>
        <translation type="vanished">Simulation du candidat %1 sur %2 scénarios...</translation>
    </message>
    <message>
        <location filename="../widgets/MainWindow.cpp" line="156" />
        <source>Candidate %1 simulated</source>
        <translation>Candidat %1 simulé</translation>
    </message>
</context>
<context>
    <name>mpct::gui::ParallelCoordinates</name>
    <message>
        <source>pi of every candidate (green admissible; excluded: orange real-time, red constraints, purple contraction, grey failure). Drag along an axis to filter the table</source>
        <translation type="vanished">pi de chaque candidat (vert admissible ; exclus : orange temps réel, rouge contraintes, violet contraction, gris échec). Glisser le long d'un axe pour filtrer le tableau</translation>
    </message>
    <message>
        <source>pi of every candidate (green admissible; excluded: orange real-time, red constraints, purple contraction, blue does not settle, grey failure). Drag along an axis to filter the table</source>
        <translation type="vanished">pi de chaque candidat (vert admissible ; exclus : orange temps réel, rouge contraintes, violet contraction, bleu ne se stabilise pas, gris échec). Faites glisser le long d'un axe pour filtrer le tableau</translation>
    </message>
    <message>
        <source>lower bound 0, upper bound 1 (penalties on a log scale)</source>
        <translation type="vanished">borne inférieure 0, borne supérieure 1 (pénalités en échelle log)</translation>
    </message>
    <message>
        <location filename="../widgets/ParallelCoordinates.cpp" line="78" />
        <source>Green: admissible, on to its cost and load. Excluded: orange real-time, red constraints, purple contraction, blue does not settle, grey failure.&lt;br&gt;Drag along an axis to filter the table.</source>
        <translation>Vert : admissible, jusqu'à son coût et sa charge. Exclus : orange temps réel, rouge contraintes, violet contraction, bleu ne se stabilise pas, gris échec.&lt;br&gt;Faites glisser le long d'un axe pour filtrer le tableau.</translation>
    </message>
    <message>
        <location filename="../widgets/ParallelCoordinates.cpp" line="111" />
        <source>cost</source>
        <translation>coût</translation>
    </message>
    <message>
        <location filename="../widgets/ParallelCoordinates.cpp" line="116" />
        <source>load</source>
        <translation>charge</translation>
    </message>
    <message>
        <location filename="../widgets/ParallelCoordinates.cpp" line="275" />
        <source>brush</source>
        <translation>sélection</translation>
    </message>
    <message>
        <location filename="../widgets/ParallelCoordinates.cpp" line="281" />
        <source>%1 in [%2, %3]</source>
        <translation>%1 dans [%2, %3]</translation>
    </message>
    <message>
        <location filename="../widgets/ParallelCoordinates.cpp" line="287" />
        <source>Filtered: %1 (click an axis to clear)</source>
        <translation>Filtré : %1 (cliquez sur un axe pour effacer)</translation>
    </message>
</context>
<context>
    <name>mpct::gui::ProblemEditor</name>
    <message>
        <location filename="../widgets/ProblemEditor.cpp" line="79" />
        <source>line %1, column %2: %3</source>
        <translation>ligne %1, colonne %2 : %3</translation>
    </message>
    <message>
        <location filename="../widgets/ProblemEditor.cpp" line="105" />
        <source>Valid: nx = %1, nu = %2, np = %3, nq = %4, nc = %5</source>
        <translation>Valide : nx = %1, nu = %2, np = %3, nq = %4, nc = %5</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/ProblemEditor.cpp" line="112" />
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n erreur</numerusform><numerusform>%n erreurs</numerusform></translation>
    </message>
</context>
<context>
    <name>mpct::gui::ProjectController</name>
    <message>
        <location filename="../widgets/ProjectController.cpp" line="47" />
        <location filename="../widgets/ProjectController.cpp" line="64" />
        <source>a job is running</source>
        <translation>une tâche est en cours</translation>
    </message>
    <message>
        <location filename="../widgets/ProjectController.cpp" line="82" />
        <source>no project is open</source>
        <translation>aucun projet n'est ouvert</translation>
    </message>
    <message>
        <location filename="../widgets/ProjectController.cpp" line="220" />
        <source>Simulating candidate %1</source>
        <translation>Simulation du candidat %1</translation>
    </message>
    <message>
        <location filename="../widgets/ProjectController.cpp" line="236" />
        <source>Simulating for %1</source>
        <translation>Simulation sur %1</translation>
    </message>
    <message>
        <location filename="../widgets/ProjectController.cpp" line="250" />
        <source>Calibrating this machine (%1 solver)</source>
        <translation>Calibrage de cette machine (solveur %1)</translation>
    </message>
</context>
<context>
    <name>mpct::gui::ResultsPanel</name>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="30" />
        <source>No study yet: set up the problem and the search space, then Study &gt; Run.</source>
        <translation>Pas encore d'étude : préparez le problème et l'espace de recherche, puis Étude &gt; Lancer.</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="42" />
        <source>%v / %m</source>
        <translation>%v / %m</translation>
    </message>
    <message>
        <source>Excluded configurations vs batch</source>
        <translation type="vanished">Configurations exclues par lot</translation>
    </message>
    <message>
        <source>Why, per batch</source>
        <translation type="vanished">Pourquoi, par lot</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="58" />
        <source>Exclusions</source>
        <translation>Exclusions</translation>
    </message>
    <message>
        <source>all candidates</source>
        <translation type="vanished">tous les candidats</translation>
    </message>
    <message>
        <source>admissible</source>
        <translation type="vanished">admissible</translation>
    </message>
    <message>
        <source>excluded</source>
        <translation type="vanished">exclu</translation>
    </message>
    <message>
        <source>Show</source>
        <translation type="vanished">Afficher</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="59" />
        <source>Candidates</source>
        <translation>Candidats</translation>
    </message>
    <message>
        <source>Cost vs worst real-time margin C_RT (admissible settings; click to select)</source>
        <translation type="vanished">Coût en fonction de la pire marge temps réel C_RT (réglages admissibles ; cliquer pour choisir)</translation>
    </message>
    <message>
        <source>Cost vs computational load (admissible settings; click to select, then Export)</source>
        <translation type="vanished">Coût en fonction de la charge de calcul (réglages admissibles ; cliquer pour choisir, puis Exporter)</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="60" />
        <source>Trade-off</source>
        <translation>Compromis</translation>
    </message>
    <message>
        <source>States (dashed: set-points)</source>
        <translation type="vanished">États (tirets : consignes)</translation>
    </message>
    <message>
        <source>Controls (dashed: saturation)</source>
        <translation type="vanished">Commandes (tirets : saturations)</translation>
    </message>
    <message>
        <source>Constraint violation (dashed: c_max)</source>
        <translation type="vanished">Violation des contraintes (tirets : c_max)</translation>
    </message>
    <message>
        <source>Solver time per update (dashed: budget)</source>
        <translation type="vanished">Temps de calcul par mise à jour (tirets : budget)</translation>
    </message>
    <message>
        <source>Open-loop cost J_ol(k)</source>
        <translation type="vanished">Coût en boucle ouverte J_ol(k)</translation>
    </message>
    <message>
        <source>Simulate this candidate</source>
        <translation type="vanished">Simuler ce candidat</translation>
    </message>
    <message>
        <source>Runs the selected setting in closed loop on the scenarios of A0 and stores the trajectories</source>
        <translation type="vanished">Simule le réglage choisi en boucle fermée sur les scénarios de A0 et enregistre les trajectoires</translation>
    </message>
    <message>
        <source>Scenarios (select several to overlay)</source>
        <translation type="vanished">Scénarios (en choisir plusieurs pour superposer)</translation>
    </message>
    <message>
        <source>Follow the run</source>
        <translation type="vanished">Suivre le calcul</translation>
    </message>
    <message>
        <source>While a study runs, show a closed loop it has just simulated (4 times a second; studies in worker processes, Ipopt with several jobs, show none)</source>
        <translation type="vanished">Pendant une étude, montrer une boucle fermée qu'elle vient de simuler (4 fois par seconde ; les études en processus séparés, Ipopt avec plusieurs tâches, n'en montrent pas)</translation>
    </message>
    <message>
        <source>Scenarios (select several to overlay; Ctrl+click candidates in the table to compare them)</source>
        <translation type="vanished">Scénarios (en choisir plusieurs pour les superposer ; Ctrl+clic sur des candidats du tableau pour les comparer)</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="61" />
        <source>Trajectories</source>
        <translation>Trajectoires</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="62" />
        <source>Parallel coordinates</source>
        <translation>Coordonnées parallèles</translation>
    </message>
    <message>
        <source>The closed loops of candidate %1 cannot be shown: %2</source>
        <translation type="vanished">Les boucles fermées du candidat %1 ne peuvent pas être affichées : %2</translation>
    </message>
    <message>
        <source>batch %1, scenario %2</source>
        <translation type="vanished">lot %1, scénario %2</translation>
    </message>
    <message>
        <source>live: batch %1, scenario %2</source>
        <translation type="vanished">en direct : lot %1, scénario %2</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="120" />
        <location filename="../widgets/ResultsPanel.cpp" line="257" />
        <source>Running: phase 1 (dichotomy on A0)...</source>
        <translation>En cours : phase 1 (dichotomie sur A0)...</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="174" />
        <source>Study %1: %2 admissible of %3 candidates</source>
        <translation>Étude %1 : %2 admissibles sur %3 candidats</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="181" />
        <source>, 1 distinct setting</source>
        <translation>, 1 réglage distinct</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="181" />
        <source>, %1 distinct settings</source>
        <translation>, %1 réglages distincts</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="183" />
        <source> - the cost / load front (Study tab, alpha search) also tries cheaper settings</source>
        <translation> - le front coût / charge (onglet Étude, recherche d'alpha) essaie aussi des réglages moins coûteux</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="186" />
        <source> - they reached alpha = 1, the same setting for all, and it failed: on the Study tab, let phase 1 look for the largest admissible alpha</source>
        <translation> - ils ont atteint alpha = 1, le même réglage pour tous, et il a échoué : dans l'onglet Étude, faites chercher à la phase 1 le plus grand alpha admissible</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="159" />
        <source>in phase 1 (the dichotomy on A0)</source>
        <translation>en phase 1 (la dichotomie sur A0)</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="64" />
        <source>Importance</source>
        <translation>Importance</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="160" />
        <source>after batch %1 of %2</source>
        <translation>après le lot %1 sur %2</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="161" />
        <source>Study %1, %2 %3: %4 surviving so far (their costs over the batches they passed), %5 excluded, of %6 candidates; %7 evaluations stored. Resume continues from there without running them again.</source>
        <translation>Étude %1, %2 %3 : %4 encore en lice (leur coût sur les lots réussis), %5 exclus, sur %6 candidats ; %7 évaluations enregistrées. Reprendre continue à partir de là sans les refaire.</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="165" />
        <source>not finished (running, or stopped without a word)</source>
        <translation>non terminée (en cours, ou arrêtée sans prévenir)</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="167" />
        <source>interrupted</source>
        <translation>interrompue</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="178" />
        <source> (1 distinct setting in all)</source>
        <translation> (1 réglage distinct en tout)</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="179" />
        <source> (%1 distinct settings in all)</source>
        <translation> (%1 réglages distincts en tout)</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="193" />
        <source>Certificate: %1</source>
        <translation>Certificat : %1</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="232" />
        <source>, about %1 s left</source>
        <translation>, environ %1 s restantes</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="234" />
        <source>Paused</source>
        <translation>En pause</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="234" />
        <source>Running</source>
        <translation>En cours</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="235" />
        <source>%1: phase %2, batch %3/%4, %5 evaluations, %6 excluded, %7 s elapsed%8</source>
        <translation>%1 : phase %2, lot %3/%4, %5 évaluations, %6 exclus, %7 s écoulées%8</translation>
    </message>
    <message>
        <location filename="../widgets/ResultsPanel.cpp" line="256" />
        <source>Paused: phase 1 (dichotomy on A0)</source>
        <translation>En pause : phase 1 (dichotomie sur A0)</translation>
    </message>
    <message>
        <source>Running: phase %1, batch %2/%3, %4 evaluations, %5 excluded, %6 s elapsed%7</source>
        <translation type="vanished">En cours : phase %1, lot %2/%3, %4 évaluations, %5 exclus, %6 s écoulées%7</translation>
    </message>
    <message>
        <source>batch</source>
        <translation type="vanished">lot</translation>
    </message>
    <message>
        <source>excluded configurations</source>
        <translation type="vanished">configurations exclues</translation>
    </message>
    <message>
        <source>numerical failure</source>
        <translation type="vanished">échec numérique</translation>
    </message>
    <message>
        <source>excluded in the batch</source>
        <translation type="vanished">exclus dans le lot</translation>
    </message>
    <message>
        <source>certified front</source>
        <translation type="vanished">front certifié</translation>
    </message>
    <message>
        <source>load: worst solve time / budget (1 = the whole budget)</source>
        <translation type="vanished">charge : pire temps de résolution / budget (1 = tout le budget)</translation>
    </message>
    <message>
        <source>worst C_RT (negative: margin left)</source>
        <translation type="vanished">pire C_RT (négatif : marge restante)</translation>
    </message>
    <message>
        <source>cost</source>
        <translation type="vanished">coût</translation>
    </message>
    <message>
        <source>violation</source>
        <translation type="vanished">violation</translation>
    </message>
    <message>
        <source>settled</source>
        <translation type="vanished">stabilisé</translation>
    </message>
    <message>
        <source>t_solver [ms]</source>
        <translation type="vanished">t_solveur [ms]</translation>
    </message>
    <message>
        <source>J_ol</source>
        <translation type="vanished">J_ol</translation>
    </message>
    <message>
        <source>modelled</source>
        <translation type="vanished">modélisé</translation>
    </message>
    <message>
        <source>measured</source>
        <translation type="vanished">mesuré</translation>
    </message>
    <message>
        <source>min</source>
        <translation type="vanished">min</translation>
    </message>
    <message>
        <source>max</source>
        <translation type="vanished">max</translation>
    </message>
    <message>
        <source>c_max</source>
        <translation type="vanished">c_max</translation>
    </message>
    <message>
        <source>budget dev_acc*tau_u</source>
        <translation type="vanished">budget dev_acc*tau_u</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation type="vanished">t [s]</translation>
    </message>
    <message>
        <source>x</source>
        <translation type="vanished">x</translation>
    </message>
    <message>
        <source>u</source>
        <translation type="vanished">u</translation>
    </message>
    <message>
        <source>max_i max(0, c_i)</source>
        <translation type="vanished">max_i max(0, c_i)</translation>
    </message>
    <message>
        <source>ms</source>
        <translation type="vanished">ms</translation>
    </message>
</context>
<context>
    <name>mpct::gui::SearchSpacePanel</name>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="141" />
        <source>Component</source>
        <translation>Composante</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="142" />
        <source>Lower bound</source>
        <translation>Borne inférieure</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="143" />
        <source>Upper bound</source>
        <translation>Borne supérieure</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="144" />
        <source>Shape sigma</source>
        <translation>Forme sigma</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="145" />
        <source>Lower / upper bound</source>
        <translation>Borne inférieure / supérieure</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="146" />
        <source>Shape</source>
        <translation>Forme</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="148" />
        <source>kappa (updating period / tau)</source>
        <translation>kappa (période de mise à jour / tau)</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="148" />
        <source>mu_d (prediction precision)</source>
        <translation>mu_d (précision de prédiction)</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="148" />
        <source>N_pred (horizon)</source>
        <translation>N_pred (horizon)</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="149" />
        <source>n_ctr (control instants)</source>
        <translation>n_ctr (instants de commande)</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="149" />
        <source>rho_f (terminal weight)</source>
        <translation>rho_f (poids terminal)</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="149" />
        <source>rho_cstr (constraint weight)</source>
        <translation>rho_cstr (poids des contraintes)</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="150" />
        <source>max_iter (solver iterations)</source>
        <translation>max_iter (itérations du solveur)</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="180" />
        <source>n_ctr rises from n_ctr_min to N_pred(alpha)</source>
        <translation>n_ctr croît de n_ctr_min à N_pred(alpha)</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="193" />
        <source>sigma &gt; 0: pi rises slowly then fast (alpha^sigma); sigma &lt; 0: fast then slowly</source>
        <translation>sigma &gt; 0 : pi monte lentement puis vite (alpha^sigma) ; sigma &lt; 0 : vite puis lentement</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="220" />
        <source>Interpolate rho_f and rho_cstr on a log scale</source>
        <translation>Interpoler rho_f et rho_cstr en échelle logarithmique</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="223" />
        <source>sigma_max</source>
        <translation>sigma_max</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="236" />
        <source>Reset bounds</source>
        <translation>Réinitialiser les bornes</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="238" />
        <source>The bounds and shapes of the defaults (the Recommended preset)</source>
        <translation>Les bornes et les formes par défaut (le préréglage Recommandé)</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="254" />
        <source>Sample candidates</source>
        <translation>Tirer des candidats</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="256" />
        <source>Show shapes</source>
        <translation>Afficher les formes</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="257" />
        <source>Curves of</source>
        <translation>Courbes de</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="259" />
        <source>sampled candidates for</source>
        <translation>candidats tirés pour</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="276" />
        <location filename="../widgets/SearchSpacePanel.cpp" line="458" />
        <source>pi_i(alpha), each normalised to its range</source>
        <translation>pi_i(alpha), chacune normalisée sur son intervalle</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="281" />
        <source>Bounds and shapes</source>
        <translation>Bornes et formes</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="361" />
        <source>%1: the lower bound %2 is above the upper bound %3</source>
        <translation>%1 : la borne inférieure %2 dépasse la borne supérieure %3</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="367" />
        <source>%1: a log scale needs a positive lower bound</source>
        <translation>%1 : une échelle logarithmique exige une borne inférieure positive</translation>
    </message>
    <message>
        <location filename="../widgets/SearchSpacePanel.cpp" line="477" />
        <source>%1(alpha) for %2 sampled candidates</source>
        <translation>%1(alpha) pour %2 candidats tirés</translation>
    </message>
</context>
<context>
    <name>mpct::gui::StudiesPanel</name>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="78" />
        <source>Study</source>
        <translation>Étude</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="78" />
        <source>Started (UTC)</source>
        <translation>Début (UTC)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="78" />
        <source>Problem</source>
        <translation>Problème</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="79" />
        <source>Differs from the defaults</source>
        <translation>Diffère des valeurs par défaut</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="79" />
        <source>Status</source>
        <translation>État</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="79" />
        <source>Certified</source>
        <translation>Certifiés</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="79" />
        <source>Distinct</source>
        <translation>Distincts</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="80" />
        <source>Time</source>
        <translation>Durée</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="81" />
        <source>Settings that passed every scenario (so far, for a study that did not finish)</source>
        <translation>Réglages qui ont réussi tous les scénarios (jusqu'ici, pour une étude non terminée)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="83" />
        <source>Distinct settings among them (several candidates can reach one setting)</source>
        <translation>Réglages distincts parmi eux (plusieurs candidats peuvent aboutir au même réglage)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="85" />
        <source>Wall time over all the sessions that ran it</source>
        <translation>Temps écoulé sur toutes les sessions qui l'ont exécutée</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="93" />
        <source>Compare the two selected</source>
        <translation>Comparer les deux sélectionnées</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="96" />
        <source>Select two studies (Ctrl+click) to overlay their fronts and exclusion curves</source>
        <translation>Sélectionnez deux études (Ctrl+clic) pour superposer leurs fronts et leurs courbes d'exclusion</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="103" />
        <location filename="../widgets/StudiesPanel.cpp" line="135" />
        <location filename="../widgets/StudiesPanel.cpp" line="268" />
        <source>Certified fronts</source>
        <translation>Fronts certifiés</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="104" />
        <source>Excluded after each batch</source>
        <translation>Exclus après chaque lot</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="114" />
        <location filename="../widgets/StudiesPanel.cpp" line="137" />
        <source>Select two studies and press Compare.</source>
        <translation>Sélectionnez deux études et appuyez sur Comparer.</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="120" />
        <source>Click a study to show it; select two to compare them.</source>
        <translation>Cliquez sur une étude pour l'afficher ; sélectionnez-en deux pour les comparer.</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="165" />
        <source>finished</source>
        <translation>terminée</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="166" />
        <source>interrupted</source>
        <translation>interrompue</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="167" />
        <source>running or stopped</source>
        <translation>en cours ou arrêtée</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="170" />
        <source>(cannot be read)</source>
        <translation>(illisible)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="180" />
        <source>(the defaults)</source>
        <translation>(les valeurs par défaut)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="182" />
        <source> (+%1 more)</source>
        <translation> (+%1 autres)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="186" />
        <source>%1 so far</source>
        <translation>%1 jusqu'ici</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="235" />
        <source>study %1</source>
        <translation>étude %1</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="235" />
        <source>study %1 (unfinished: so far)</source>
        <translation>étude %1 (inachevée : jusqu'ici)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="244" />
        <source>%1, its settings</source>
        <translation>%1, ses réglages</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="269" />
        <source>Fronts (an unfinished study's: so far, not certified)</source>
        <translation>Fronts (celui d'une étude inachevée : jusqu'ici, non certifié)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="274" />
        <source>load: worst solve time / budget</source>
        <translation>charge : pire temps de résolution / budget</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="275" />
        <source>mean closed-loop cost</source>
        <translation>coût moyen en boucle fermée</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="288" />
        <source>batch</source>
        <translation>lot</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="296" />
        <source>excluded [% of candidates]</source>
        <translation>exclus [% des candidats]</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="310" />
        <source>problem: %1 / %2 (other texts)</source>
        <translation>problème : %1 / %2 (textes différents)</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="312" />
        <source>Studies %1 / %2: the same options and problem.</source>
        <translation>Études %1 / %2 : mêmes options et même problème.</translation>
    </message>
    <message>
        <location filename="../widgets/StudiesPanel.cpp" line="313" />
        <source>Studies %1 / %2 differ in:
%3</source>
        <translation>Les études %1 / %2 diffèrent par :
%3</translation>
    </message>
</context>
<context>
    <name>mpct::gui::StudyPanel</name>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="88" />
        <source>thread CPU time</source>
        <translation>temps CPU du fil</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="89" />
        <source>wall time (as in the paper)</source>
        <translation>temps réel écoulé (comme l'article)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="90" />
        <source>deterministic model</source>
        <translation>modèle déterministe</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="92" />
        <source>Gauss-Newton</source>
        <translation>Gauss-Newton</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="93" />
        <source>exact</source>
        <translation>exacte</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="94" />
        <source>limited-memory (Ipopt)</source>
        <translation>mémoire limitée (Ipopt)</translation>
    </message>
    <message>
        <source>Worker processes (Ipopt cannot run in two threads of one process)</source>
        <translation type="vanished">Processus de calcul (Ipopt ne peut pas tourner dans deux fils d'un même processus)</translation>
    </message>
    <message>
        <source>Ipopt (as in the paper)</source>
        <translation type="vanished">Ipopt (comme l'article)</translation>
    </message>
    <message>
        <source>fast dense solver (thread-safe)</source>
        <translation type="vanished">solveur dense rapide (sûr en parallèle)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="99" />
        <source>Draw the solver per candidate (design component)</source>
        <translation>Tirer le solveur de chaque candidat (composante de réglage)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="101" />
        <source>Meet the document's noise, disturbances and set-point steps</source>
        <translation>Subir le bruit, les perturbations et les échelons de consigne du document</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="103" />
        <source>What the problem's [scenario.noise], [scenario.d] and [scenario.q_steps] declare, drawn per scenario: the controller sees the state with noise and does not know the disturbances, and every loop must settle again after each step. Off: the paper's loop (the exact state, nominal disturbances, constant set-points). Edit them in the problem and run again to see what they change.</source>
        <translation>Ce que déclarent [scenario.noise], [scenario.d] et [scenario.q_steps] du problème, tiré par scénario : le contrôleur voit l'état bruité et ne connaît pas les perturbations, et chaque boucle doit se stabiliser de nouveau après chaque échelon. Désactivé : la boucle de l'article (l'état exact, les perturbations nominales, des consignes constantes). Modifiez-les dans le problème et relancez pour voir ce qu'ils changent.</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="110" />
        <source>largest real-time alpha (as in the paper)</source>
        <translation>le plus grand alpha temps réel (comme l'article)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="111" />
        <source>largest admissible alpha</source>
        <translation>le plus grand alpha admissible</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="112" />
        <source>cost / load front</source>
        <translation>front coût / charge</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="114" />
        <source>What phase 1 looks for on A0. On a fast device the paper's search stops every candidate at alpha = 1, the same setting for all; the admissible search backs off to a cheaper alpha that also keeps the constraints and the contraction.</source>
        <translation>Ce que la phase 1 cherche sur A0. Sur une cible rapide, la recherche de l'article arrête chaque candidat à alpha = 1, le même réglage pour tous ; la recherche admissible recule vers un alpha moins coûteux qui respecte aussi les contraintes et la contraction.</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="119" />
        <source>batch by batch (as in the paper)</source>
        <translation>lot par lot (comme dans l'article)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="120" />
        <source>learned: likely failures first</source>
        <translation>appris : échecs probables d'abord</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="122" />
        <source>How phase 2 orders its work. The learned order runs the survivors in waves of %1, those a classifier of the verdicts so far finds likeliest to fail first, and each wave runs first the batches that excluded the most settings before it. The certified settings are the same; the settings that fail cost fewer closed loops.</source>
        <translation>Comment la phase 2 ordonne son travail. L'ordre appris fait passer les survivants par vagues de %1, d'abord ceux qu'un classifieur des verdicts déjà rendus juge les plus susceptibles d'échouer, et chaque vague passe d'abord les lots qui ont exclu le plus de réglages avant elle. Les réglages certifiés sont les mêmes ; ceux qui échouent coûtent moins de boucles fermées.</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="129" />
        <source>until it settles (long run)</source>
        <translation>jusqu'à stabilisation (long terme)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="130" />
        <source>one window T (as in the paper)</source>
        <translation>une fenêtre T (comme dans l'article)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="132" />
        <source>How long each closed loop runs and what it must show. Long run: until it settles as the problem's [settle] section says (by its T_max), its open-loop cost contracting by gamma over every window T until then; the cost ranks the whole loop. The paper's: one window T, J_ol(m) &lt;= gamma J_ol(1), the cost over [0, T]; a setting that passes may diverge later.</source>
        <translation>Durée de chaque boucle fermée et ce qu'elle doit montrer. Long terme : jusqu'à stabilisation selon la section [settle] du problème (avant son T_max), le coût en boucle ouverte se contractant de gamma sur chaque fenêtre T jusque-là ; le coût classe toute la boucle. Celui de l'article : une fenêtre T, J_ol(m) &lt;= gamma J_ol(1), le coût sur [0, T] ; un réglage qui réussit peut diverger ensuite.</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="138" />
        <source>at the next update, from the predicted state (real time)</source>
        <translation>à la mise à jour suivante, depuis l'état prédit (temps réel)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="139" />
        <source>at the next update, from the measured state</source>
        <translation>à la mise à jour suivante, depuis l'état mesuré</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="140" />
        <source>at once (as in the paper)</source>
        <translation>aussitôt (comme dans l'article)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="142" />
        <source>When a solve's control reaches the plant. A real-time controller computes during the updating period and applies its result at the next instant, holding the control it committed meanwhile; it then optimises from the state it predicts there. The paper's loop applies it at once, as if the solve took no time: a setting certified so may diverge on the target.</source>
        <translation>Quand la commande d'une résolution atteint le procédé. Un contrôleur temps réel calcule pendant la période de mise à jour et applique son résultat à l'instant suivant, en maintenant entre-temps la commande engagée ; il optimise alors depuis l'état qu'il y prédit. La boucle de l'article l'applique aussitôt, comme si la résolution ne prenait aucun temps : un réglage certifié ainsi peut diverger sur la cible.</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="152" />
        <source>this machine, its profile (calibrated once, then cached)</source>
        <translation>cette machine, son profil (étalonné une fois, puis en cache)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="153" />
        <source>this machine, timed by the clock</source>
        <translation>cette machine, chronométrée par l'horloge</translation>
    </message>
    <message>
        <source>A device profile (mpctuner calibrate) models the solve times of a device: the verdicts are then the same on every machine and under any load, and dev_acc is relative to that device.</source>
        <translation type="vanished">Un profil de cible (mpctuner calibrate) modélise les temps de résolution d'une cible : les verdicts sont alors les mêmes sur toute machine et sous toute charge, et dev_acc est relatif à cette cible.</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="154" />
        <source>A device profile (mpctuner calibrate) models the solve times of a device: the verdicts are then the same on every machine and under any load, and dev_acc is relative to that device. By default this machine's own profile, measured once per problem and solver, as the command line does.</source>
        <translation>Un profil de matériel (mpctuner calibrate) modélise les temps de résolution d'un matériel : les verdicts sont alors les mêmes sur toute machine et sous toute charge, et dev_acc est relatif à ce matériel. Par défaut, le profil de cette machine, mesuré une fois par problème et par solveur, comme en ligne de commande.</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="158" />
        <source>Calibrate this machine</source>
        <translation>Étalonner cette machine</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="160" />
        <source>Measure this machine running this problem's solver path (a job with progress; the profile is cached and selected)</source>
        <translation>Mesurer cette machine sur le chemin de résolution de ce problème (une tâche avec progression ; le profil est mis en cache et choisi)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="163" />
        <source>Load profile...</source>
        <translation>Charger un profil...</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="168" />
        <location filename="../widgets/StudyPanel.cpp" line="174" />
        <source>Device profile</source>
        <translation>Profil de cible</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="169" />
        <source>Device profiles (*.toml);;All files (*)</source>
        <translation>Profils de cible (*.toml);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="193" />
        <source>Worker processes for Ipopt (it cannot run in two threads of one process), threads for the fast solver</source>
        <translation>Processus de calcul pour Ipopt (il ne peut pas tourner dans deux fils d'un processus), fils pour le solveur rapide</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="196" />
        <source>Recommended</source>
        <translation>Recommandé</translation>
    </message>
    <message>
        <source>The fast solver and the admissible alpha search: on PVTOL about a minute for the paper-scale study, with useful settings (the command line's defaults)</source>
        <translation type="vanished">Le solveur rapide et la recherche d'alpha admissible : sur le PVTOL environ une minute pour l'étude à l'échelle de l'article, avec des réglages utiles (les valeurs par défaut de la ligne de commande)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="201" />
        <source>Paper (Sec. V)</source>
        <translation>Article (sect. V)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="203" />
        <source>Ipopt and the largest real-time-feasible alpha, as in the paper</source>
        <translation>Ipopt et le plus grand alpha réalisable en temps réel, comme dans l'article</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="212" />
        <source>Preset</source>
        <translation>Préréglage</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="213" />
        <source>Candidates N_trials</source>
        <translation>Candidats N_trials</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="214" />
        <source>Scenario batches nb</source>
        <translation>Lots de scénarios nb</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="215" />
        <source>Scenarios per batch nsb</source>
        <translation>Scénarios par lot nsb</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="216" />
        <source>Contraction gamma</source>
        <translation>Contraction gamma</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="217" />
        <source>Allowed violation c_max</source>
        <translation>Violation admise c_max</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="218" />
        <source>Target speed-up dev_acc</source>
        <translation>Accélération de la cible dev_acc</translation>
    </message>
    <message>
        <source>Scenario duration T [s]</source>
        <translation type="vanished">Durée d'un scénario T [s]</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="198" />
        <source>The fast solver, the cost / load front and the long run: on PVTOL about a minute for the paper-scale study, with a choice of certified settings (the command line's defaults)</source>
        <translation>Le solveur rapide, le front coût / charge et le long terme : sur PVTOL environ une minute pour l'étude à l'échelle de l'article, avec un choix de réglages certifiés (les valeurs par défaut de la ligne de commande)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="219" />
        <source>Closed loops run</source>
        <translation>Boucles fermées simulées</translation>
    </message>
    <message>
        <source>Contraction window T [s]</source>
        <translation type="vanished">Fenêtre de contraction T [s]</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="220" />
        <source>Control applied</source>
        <translation>Commande appliquée</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="222" />
        <source>Contraction window T (the document's time unit)</source>
        <translation>Fenêtre de contraction T (unité de temps du document)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="223" />
        <source>Alpha precision eps</source>
        <translation>Précision sur alpha eps</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="224" />
        <source>Phase 1 looks for</source>
        <translation>La phase 1 cherche</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="225" />
        <source>Phase 2 order</source>
        <translation>Ordre de la phase 2</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="226" />
        <source>Candidate seed</source>
        <translation>Graine des candidats</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="227" />
        <source>Scenario seed</source>
        <translation>Graine des scénarios</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="228" />
        <source>Target device</source>
        <translation>Cible</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="229" />
        <source>Clock</source>
        <translation>Horloge</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="230" />
        <source>Solver</source>
        <translation>Solveur</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="232" />
        <source>Hessian</source>
        <translation>Hessien</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="233" />
        <source>Jobs</source>
        <translation>Processus</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="234" />
        <source>Study settings</source>
        <translation>Paramètres de l'étude</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="246" />
        <source>conservative (unrounded K)</source>
        <translation>prudente (K non arrondi)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="247" />
        <source>paper's Table I</source>
        <translation>table I de l'article</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="248" />
        <source>exact binomial</source>
        <translation>binomiale exacte</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="254" />
        <source>Size the batches from (eta, delta)</source>
        <translation>Dimensionner les lots depuis (eta, delta)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="256" />
        <source>Failure probability eta</source>
        <translation>Probabilité d'échec eta</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="257" />
        <source>Confidence parameter delta</source>
        <translation>Paramètre de confiance delta</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="258" />
        <source>Admitted failures r</source>
        <translation>Échecs admis r</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="259" />
        <source>Bound</source>
        <translation>Borne</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="260" />
        <source>Scenarios needed</source>
        <translation>Scénarios nécessaires</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="262" />
        <source>Current sizes give</source>
        <translation>Les tailles actuelles donnent</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="263" />
        <source>Certification (paper Table I)</source>
        <translation>Certification (table I de l'article)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="337" />
        <source>%1 (%2 solver, margin %3)</source>
        <translation>%1 (solveur %2, marge %3)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="386" />
        <source>With a device profile, solve times are modelled for that device</source>
        <translation>Avec un profil de cible, les temps de résolution sont modélisés pour cette cible</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="408" />
        <source>%1 scenarios</source>
        <translation>%1 scénarios</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="412" />
        <source>%1 x %2 = %3 scenarios: with confidence %4, failure probability &lt;= %5 (no failure admitted)</source>
        <translation>%1 x %2 = %3 scénarios : avec une confiance %4, probabilité d'échec &lt;= %5 (aucun échec admis)</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="421" />
        <source>; the front search counts every setting that enters phase 2 (known after phase 1, up to %1): with %1, &lt;= %2</source>
        <translation> ; la recherche du front compte chaque réglage qui entre en phase 2 (connu après la phase 1, jusqu'à %1) : avec %1, &lt;= %2</translation>
    </message>
    <message>
        <location filename="../widgets/StudyPanel.cpp" line="427" />
        <source>. Short of eta = %1: %2 scenarios are needed (Size the batches from (eta, delta))</source>
        <translation>. Insuffisant pour eta = %1 : il faut %2 scénarios (Dimensionner les lots depuis (eta, delta))</translation>
    </message>
</context>
<context>
    <name>mpct::gui::TradeOffView</name>
    <message>
        <location filename="../widgets/TradeOffView.cpp" line="28" />
        <source>Cost vs computational load (admissible settings; click to select, then Export)</source>
        <translation>Coût en fonction de la charge de calcul (réglages admissibles ; cliquer pour choisir, puis Exporter)</translation>
    </message>
    <message>
        <location filename="../widgets/TradeOffView.cpp" line="40" />
        <source>Candidate %1 (%2 solver)
%3
cost %4, load %5 (worst solve time / budget)</source>
        <translation>Candidat %1 (solveur %2)
%3
coût %4, charge %5 (pire temps de résolution / budget)</translation>
    </message>
    <message>
        <source>admissible</source>
        <translation type="vanished">admissible</translation>
    </message>
    <message>
        <location filename="../widgets/TradeOffView.cpp" line="75" />
        <source>certified front</source>
        <translation>front certifié</translation>
    </message>
    <message>
        <location filename="../widgets/TradeOffView.cpp" line="75" />
        <source>front so far (not certified yet)</source>
        <translation>front jusqu'ici (pas encore certifié)</translation>
    </message>
    <message>
        <location filename="../widgets/TradeOffView.cpp" line="95" />
        <source>load: worst solve time / budget (1 = the whole budget)</source>
        <translation>charge : pire temps de résolution / budget (1 = tout le budget)</translation>
    </message>
    <message>
        <location filename="../widgets/TradeOffView.cpp" line="96" />
        <source>cost</source>
        <translation>coût</translation>
    </message>
    <message>
        <location filename="../widgets/TradeOffView.cpp" line="120" />
        <source>selected</source>
        <translation>sélectionné</translation>
    </message>
</context>
<context>
    <name>mpct::gui::TrajectoriesView</name>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="31" />
        <location filename="../widgets/TrajectoriesView.cpp" line="558" />
        <source>States (dashed: set-points)</source>
        <translation>États (tirets : consignes)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="31" />
        <source>Controls (dashed: saturation)</source>
        <translation>Commandes (tirets : saturations)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="32" />
        <source>Constraint violation (dashed: c_max)</source>
        <translation>Violation des contraintes (tirets : c_max)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="32" />
        <source>Solver time per update (dashed: budget)</source>
        <translation>Temps de calcul par mise à jour (tirets : budget)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="33" />
        <source>Open-loop cost J_ol(k)</source>
        <translation>Coût en boucle ouverte J_ol(k)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="42" />
        <source>Simulate this candidate</source>
        <translation>Simuler ce candidat</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="45" />
        <source>Runs the selected setting in closed loop on the scenarios of A0 and stores the trajectories</source>
        <translation>Simule le réglage choisi en boucle fermée sur les scénarios de A0 et enregistre les trajectoires</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="51" />
        <source>Follow the run</source>
        <translation>Suivre le calcul</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="53" />
        <source>While a study runs, show a closed loop it has just simulated (4 times a second; studies in worker processes, Ipopt with several jobs, show none)</source>
        <translation>Pendant une étude, montrer une boucle fermée qu'elle vient de simuler (4 fois par seconde ; les études en processus séparés, Ipopt avec plusieurs tâches, n'en montrent pas)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="61" />
        <source>Scenarios (select several to overlay; Ctrl+click candidates in the table to compare them)</source>
        <translation>Scénarios (en choisir plusieurs pour les superposer ; Ctrl+clic sur des candidats du tableau pour les comparer)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="74" />
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="75" />
        <source>How long "Simulate for longer" runs the selected candidates' closed loops on the chosen scenario (by default 10 T, or twice the problem's T_max in the long run)</source>
        <translation>Durée pendant laquelle « Simuler plus longtemps » fait tourner les boucles fermées des candidats choisis sur le scénario choisi (par défaut 10 T, ou deux fois le T_max du problème en long terme)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="77" />
        <source>Simulate for longer</source>
        <translation>Simuler plus longtemps</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="79" />
        <source>Runs the selected candidates on the chosen scenario for the time beside, as a job, and draws those closed loops over the stored ones</source>
        <translation>Simule les candidats choisis sur le scénario choisi pendant la durée indiquée, comme une tâche, et trace ces boucles fermées par-dessus celles enregistrées</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="89" />
        <source>Run for longer:</source>
        <translation>Simuler plus longtemps :</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="132" />
        <source>Select a candidate in the table, the trade-off chart or the parallel coordinates to see its closed loops.</source>
        <translation>Choisissez un candidat dans le tableau, le graphique de compromis ou les coordonnées parallèles pour voir ses boucles fermées.</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="134" />
        <source>Candidate %1 has no stored closed loops: Simulate this candidate runs them on the scenarios of A0.</source>
        <translation>Le candidat %1 n'a pas de boucles fermées enregistrées : Simuler ce candidat les calcule sur les scénarios de A0.</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="137" />
        <source>Candidate %1: its closed loops are stored when the study ends.</source>
        <translation>Candidat %1 : ses boucles fermées sont enregistrées à la fin de l'étude.</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="149" />
        <source>candidate %1 (%2), as the study runs it</source>
        <translation>candidat %1 (%2), tel que l'étude le fait tourner</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="152" />
        <source>a setting phase 1 is trying (%1)</source>
        <translation>un réglage que la phase 1 essaie (%1)</translation>
    </message>
    <message>
        <source>a closed loop the study has just simulated</source>
        <translation type="vanished">une boucle fermée que l'étude vient de simuler</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="153" />
        <source>candidate %1 (%2)</source>
        <translation>candidat %1 (%2)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="154" />
        <source>candidate %1</source>
        <translation>candidat %1</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="159" />
        <location filename="../widgets/TrajectoriesView.cpp" line="241" />
        <source>batch %1, scenario %2</source>
        <translation>lot %1, scénario %2</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="163" />
        <source>: x0 = %1</source>
        <translation> : x0 = %1</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="165" />
        <source>, p = %1</source>
        <translation>, p = %1</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="167" />
        <source>, q = %1</source>
        <translation>, q = %1</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="170" />
        <source>%1 scenarios overlaid (tagged [n])</source>
        <translation>%1 scénarios superposés (marqués [n])</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="300" />
        <source>live: candidate %1, batch %2, scenario %3</source>
        <translation>en direct : candidat %1, lot %2, scénario %3</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="360" />
        <source> measured</source>
        <translation> mesuré</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="417" />
        <source> (disturbance)</source>
        <translation> (perturbation)</translation>
    </message>
    <message>
        <source>solid</source>
        <translation type="vanished">plein</translation>
    </message>
    <message>
        <source>dashed</source>
        <translation type="vanished">tirets</translation>
    </message>
    <message>
        <source>dotted</source>
        <translation type="vanished">pointillés</translation>
    </message>
    <message>
        <source>dash-dot</source>
        <translation type="vanished">tiret-point</translation>
    </message>
    <message>
        <source>dash-dot-dot</source>
        <translation type="vanished">tiret-point-point</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="176" />
        <source>%1 #%2 [%3]</source>
        <translation>%1 n°%2 [%3]</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="180" />
        <source>. Lines: %1 (the legend names the first)</source>
        <translation>. Lignes : %1 (la légende nomme la première)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="182" />
        <source>; each red budget line has the style of its loop</source>
        <translation> ; chaque ligne rouge de budget a le style de sa boucle</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="184" />
        <source>%1 on %2</source>
        <translation>%1 sur %2</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="227" />
        <source>The closed loops of candidate %1 cannot be shown: %2</source>
        <translation>Les boucles fermées du candidat %1 ne peuvent pas être affichées : %2</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="304" />
        <source>live: batch %1, scenario %2</source>
        <translation>en direct : lot %1, scénario %2</translation>
    </message>
    <message>
        <source> (to %1 s)</source>
        <translation type="vanished"> (jusqu'à %1 s)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="437" />
        <source>violation</source>
        <translation>violation</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="458" />
        <source>settled</source>
        <translation>stabilisé</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="470" />
        <source>t_solver [ms]</source>
        <translation>t_solveur [ms]</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="473" />
        <location filename="../widgets/TrajectoriesView.cpp" line="563" />
        <source>J_ol</source>
        <translation>J_ol</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="483" />
        <source>modelled</source>
        <translation>modélisé</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="485" />
        <source>measured</source>
        <translation>mesuré</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="509" />
        <source>min</source>
        <translation>min</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="510" />
        <source>max</source>
        <translation>max</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="514" />
        <source>c_max</source>
        <translation>c_max</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="519" />
        <source>budget</source>
        <translation>budget</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="548" />
        <source> (to %1 %2)</source>
        <translation> (jusqu'à %1 %2)</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="557" />
        <source>t [%1]</source>
        <translation>t [%1]</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="558" />
        <source>States</source>
        <translation>États</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="562" />
        <source>ms of computation</source>
        <translation>ms de calcul</translation>
    </message>
    <message>
        <source>budget dev_acc*tau_u</source>
        <translation type="vanished">budget dev_acc*tau_u</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation type="vanished">t [s]</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="559" />
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="560" />
        <source>u</source>
        <translation>u</translation>
    </message>
    <message>
        <location filename="../widgets/TrajectoriesView.cpp" line="561" />
        <source>max_i max(0, c_i)</source>
        <translation>max_i max(0, c_i)</translation>
    </message>
    <message>
        <source>ms</source>
        <translation type="vanished">ms</translation>
    </message>
</context>
</TS>