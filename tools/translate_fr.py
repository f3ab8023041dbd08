#!/usr/bin/env python3
"""Fills translations/mpctuner_fr.ts from the table below (run after `ninja update_translations`).
Strings not in the table stay marked unfinished, so lupdate and Qt Linguist show what is left."""
import sys
import xml.etree.ElementTree as ET

FR = {
    "; the front search counts every setting that enters phase 2 (known after phase 1, up to %1): with %1, <= %2":
        " ; la recherche du front compte chaque réglage qui entre en phase 2 (connu après la phase 1, jusqu'à %1) : avec %1, <= %2",
    ". Short of eta = %1: %2 scenarios are needed (Size the batches from (eta, delta))":
        ". Insuffisant pour eta = %1 : il faut %2 scénarios (Dimensionner les lots depuis (eta, delta))",
    "candidate %1 (%2), as the study runs it": "candidat %1 (%2), tel que l'étude le fait tourner",
    "a setting phase 1 is trying (%1)": "un réglage que la phase 1 essaie (%1)",
    "load": "charge",
    "Computational load: the worst solve time over its budget (1 = the whole budget; C_RT + 1), the trade-off chart's axis":
        "Charge de calcul : le pire temps de résolution rapporté à son budget (1 = tout le budget ; C_RT + 1), l'axe du graphique du compromis",
    "live: candidate %1, batch %2, scenario %3": "en direct : candidat %1, lot %2, scénario %3",
    "States": "États",
    "solver": "solveur",
    "certified": "certifié", "passed so far": "réussi jusqu'ici",
    "certified: passed every scenario of a finished study; passed so far: every scenario of the batches run until now; excluded: failed one; pending: not evaluated yet":
        "certifié : a réussi chaque scénario d'une étude terminée ; réussi jusqu'ici : chaque scénario des lots déjà passés ; exclu : en a échoué un ; en attente : pas encore évalué",
    "admissible (certified, or passed so far)": "admissibles (certifiés, ou réussis jusqu'ici)",
    "Export the certified controller, a setting or the results": "Exporter le contrôleur certifié, un réglage ou les résultats",
    "Export needs a finished study: what an unfinished one holds is not certified (Study > Resume finishes it)":
        "L'export demande une étude terminée : ce que contient une étude inachevée n'est pas certifié (Étude > Reprendre la termine)",
    "study %1 (unfinished: so far)": "étude %1 (inachevée : jusqu'ici)",
    "Fronts (an unfinished study's: so far, not certified)": "Fronts (celui d'une étude inachevée : jusqu'ici, non certifié)",
    "front so far (not certified yet)": "front jusqu'ici (pas encore certifié)",
    "fast": "rapide",
    "The window's size (default 1400x900).": "La taille de la fenêtre (par défaut 1400x900).",
    "solid": "plein", "dashed": "tirets", "dotted": "pointillés", "dash-dot": "tiret-point",
    "dash-dot-dot": "tiret-point-point", "%1 #%2 [%3]": "%1 n°%2 [%3]",
    ". Lines: %1 (the legend names the first)": ". Lignes : %1 (la légende nomme la première)",
    "Show this results tab (0-6).": "Afficher cet onglet de résultats (0-6).",
    "at rest (every state moving by at most %1 of its range) for %2": "au repos (chaque état bouge d'au plus %1 de son étendue) pendant %2",
    " and ": " et ",
    "%1 within %2 of its set-point for %3": "%1 à moins de %2 de sa consigne pendant %3",
    "%1 within %2 of their set-points for %3": "%1 à moins de %2 de leurs consignes pendant %3",
    "each closed loop settled by T_max = %1 %2 (%3), its open-loop cost contracting by gamma = %4 over every %5 %2 window until then": "chaque boucle fermée stabilisée avant T_max = %1 %2 (%3), son coût en boucle ouverte se contractant d'un facteur gamma = %4 sur chaque fenêtre de %5 %2 jusque-là",
    "over the window T = %1 %2, J_ol(m) <= gamma J_ol(1) with gamma = %3": "sur la fenêtre T = %1 %2, J_ol(m) <= gamma J_ol(1) avec gamma = %3",
    "exact binomial": "binomiale exacte", "the paper's": "de l'article", "conservative": "prudente",
    "every admissible setting passed all %1 scenarios (%2, every solve within dev_acc tau_u (dev_acc = %3), every constraint violation at most c_max = %4); with confidence %5, its failure probability is at most %6 (%7 bound, N_trials = %8, r = %9)": "chaque réglage admissible a passé les %1 scénarios (%2, chaque résolution en moins de dev_acc tau_u (dev_acc = %3), chaque violation de contrainte d'au plus c_max = %4) ; avec une confiance de %5, sa probabilité d'échec est d'au plus %6 (borne %7, N_trials = %8, r = %9)",
    "What decided this study, component by component": "Ce qui a décidé cette étude, composante par composante",
    "<b>Admission</b>: the admissible settings' mean position minus the excluded ones', a position being where the component lies between its bounds (0 lower, 1 upper; the penalties on a log scale). Positive: admission favours large values; near 0: the component did not decide it. <b>Cost</b>: Spearman's rank correlation of the component with the cost over the admissible settings (positive: larger values cost more). Both range over [-1, 1]; a missing bar has too few settings.": "<b>Admission</b> : position moyenne des réglages admissibles moins celle des exclus, la position étant l'endroit où la composante se situe entre ses bornes (0 basse, 1 haute ; les pénalités en échelle logarithmique). Positive : l'admission favorise les grandes valeurs ; proche de 0 : la composante n'a pas décidé. <b>Coût</b> : corrélation de rang de Spearman de la composante avec le coût sur les réglages admissibles (positive : les grandes valeurs coûtent plus). Les deux vont de -1 à 1 ; une barre absente a trop peu de réglages.",
    "admission (admissible - excluded)": "admission (admissibles - exclus)",
    "cost (rank correlation)": "coût (corrélation de rang)",
    "-1 to 1": "de -1 à 1",
    "Simulating candidate %1 for %2 %3...": "Simulation du candidat %1 sur %2 %3...",
    "Simulating %1 candidates for %2 %3...": "Simulation de %1 candidats sur %2 %3...",
    "Simulating for %1 %2": "Simulation sur %1 %2",
    "Green: admissible, on to its cost and load. Excluded: orange real-time, red constraints, purple contraction, blue does not settle, grey failure.<br>Drag along an axis to filter the table.": "Vert : admissible, jusqu'à son coût et sa charge. Exclus : orange temps réel, rouge contraintes, violet contraction, bleu ne se stabilise pas, gris échec.<br>Faites glisser le long d'un axe pour filtrer le tableau.",
    "load": "charge",
    "%1 in [%2, %3]": "%1 dans [%2, %3]",
    "Filtered: %1 (click an axis to clear)": "Filtré : %1 (cliquez sur un axe pour effacer)",
    "Importance": "Importance",
    " (to %1 %2)": " (jusqu'à %1 %2)",
    "CSTR in hours (control moves, temperature bounds)": "CSTR en heures (mouvements de commande, bornes de température)",
    "Real-time NMPC tuning workbench": "Atelier de réglage de NMPC temps réel",
    "Open this project file.": "Ouvrir ce fichier de projet.",
    "Load this problem document.": "Charger ce document de problème.",
    "Save a screenshot of the window and exit.": "Enregistrer une capture de la fenêtre et quitter.",
    "status": "état", "cost": "coût", "exclusion reason": "motif d'exclusion",
    "admissible": "admissible", "excluded": "exclu", "pending": "en attente",
    "%1 in batch %2, scenario %3 (alpha %4)": "%1 au lot %2, scénario %3 (alpha %4)",
    "Export": "Exporter", "Chosen setting as JSON": "Réglage choisi en JSON",
    "Chosen setting as a C header": "Réglage choisi en en-tête C",
    "Admissible settings as CSV": "Réglages admissibles en CSV",
    "Per-scenario indicators as CSV": "Indicateurs par scénario en CSV",
    "best admissible": "meilleur admissible", "Browse...": "Parcourir...",
    "Export to": "Exporter vers", "Format": "Format", "Candidate": "Candidat", "File": "Fichier",
    "Cannot write %1: %2": "Impossible d'écrire %1 : %2",
    "Choose a file to export to.": "Choisissez un fichier de destination.",
    "Export failed": "Échec de l'export",
    "1 Problem": "1 Problème", "2 Search space": "2 Espace de recherche", "3 Study": "3 Étude", "4 Results": "4 Résultats",
    "Study %1 interrupted; Study > Resume continues it": "Étude %1 interrompue ; Étude > Reprendre la poursuit",
    "Study %1 finished": "Étude %1 terminée", "Study failed": "Échec de l'étude",
    "problem valid": "problème valide", "problem has errors": "le problème contient des erreurs",
    "&File": "&Fichier", "&New project": "&Nouveau projet", "&Open project...": "&Ouvrir un projet...",
    "Open project": "Ouvrir un projet", "MPC Tuner projects (*.mpcproj)": "Projets MPC Tuner (*.mpcproj)",
    "Open problem &document...": "Ouvrir un &document de problème...", "Open problem": "Ouvrir un problème",
    "Problem documents (*.toml)": "Documents de problème (*.toml)", "Cannot read %1": "Impossible de lire %1",
    "Open &recent": "Projets &récents", "&Save": "&Enregistrer", "Save project": "Enregistrer le projet",
    "Saved %1": "%1 enregistré", "Save project &as...": "Enregistrer le projet &sous...",
    "Save project as": "Enregistrer le projet sous", "&Export...": "E&xporter...",
    "Run or open a finished study first.": "Lancez ou ouvrez d'abord une étude terminée.",
    "&Quit": "&Quitter", "E&xamples": "E&xemples", "PVTOL aircraft (paper Sec. V)": "Avion PVTOL (article, sect. V)",
    "CSTR reactor": "Réacteur CSTR", "&Study": "É&tude", "&Run": "&Lancer", "&Pause": "&Pause", "&Cancel": "&Annuler",
    "Resume &interrupted study": "Reprendre l'étude &interrompue", "&Language": "&Langue",
    "System default": "Langue du système", "Language": "Langue",
    "The language changes the next time the workbench starts.": "La langue change au prochain démarrage de l'atelier.",
    "&Help": "&Aide", "&About": "À &propos", "About MPC Tuner Workbench": "À propos de MPC Tuner Workbench",
    "Study": "Étude", "(no project)": "(pas de projet)", "%1 - MPC Tuner Workbench": "%1 - MPC Tuner Workbench",
    "Opened read-only: %1": "Ouvert en lecture seule : %1", "running": "en cours", "idle": "inactif",
    "Run study": "Lancer l'étude",
    "The problem has errors; they are listed under the editor.": "Le problème contient des erreurs ; elles sont listées sous l'éditeur.",
    "Resume study": "Reprendre l'étude", "Res&ume": "Rep&rendre", "paused": "en pause",
    "line %1, column %2: %3": "ligne %1, colonne %2 : %3",
    "Valid: nx = %1, nu = %2, np = %3, nq = %4, nc = %5": "Valide : nx = %1, nu = %2, np = %3, nq = %4, nc = %5",
    "No study yet: set up the problem and the search space, then Study > Run.":
        "Pas encore d'étude : préparez le problème et l'espace de recherche, puis Étude > Lancer.",
    "Excluded configurations vs batch": "Configurations exclues par lot", "Exclusions": "Exclusions",
    "all candidates": "tous les candidats", "Show": "Afficher", "Candidates": "Candidats",
    "Cost vs computational load (admissible settings; click to select, then Export)":
        "Coût en fonction de la charge de calcul (réglages admissibles ; cliquer pour choisir, puis Exporter)",
    "Trade-off": "Compromis", "States (dashed: set-points)": "États (tirets : consignes)",
    "Controls (dashed: saturation)": "Commandes (tirets : saturations)",
    "Constraint violation (dashed: c_max)": "Violation des contraintes (tirets : c_max)",
    "Solver time per update (dashed: budget)": "Temps de calcul par mise à jour (tirets : budget)",
    "; each red budget line has the style of its loop": " ; chaque ligne rouge de budget a le style de sa boucle",
    "Open-loop cost J_ol(k)": "Coût en boucle ouverte J_ol(k)",
    "Scenarios (select several to overlay)": "Scénarios (en choisir plusieurs pour superposer)",
    "Trajectories": "Trajectoires", "batch %1, scenario %2": "lot %1, scénario %2",
    "Running: phase 1 (dichotomy on A0)...": "En cours : phase 1 (dichotomie sur A0)...",
    "Study %1: %2 admissible of %3 candidates": "Étude %1 : %2 admissibles sur %3 candidats",
    ", about %1 s left": ", environ %1 s restantes",
    "Running: phase %1, batch %2/%3, %4 evaluations, %5 excluded, %6 s elapsed%7":
        "En cours : phase %1, lot %2/%3, %4 évaluations, %5 exclus, %6 s écoulées%7",
    "batch": "lot", "excluded configurations": "configurations exclues",
    "load: worst solve time / budget (1 = the whole budget)":
        "charge : pire temps de résolution / budget (1 = tout le budget)",
    "certified front": "front certifié", "cost / load front": "front coût / charge",
    "Phase 2 order": "Ordre de la phase 2",
    "batch by batch (as in the paper)": "lot par lot (comme dans l'article)",
    "learned: likely failures first": "appris : échecs probables d'abord",
    "How phase 2 orders its work. The learned order runs the survivors in waves of %1, those a classifier of the "
    "verdicts so far finds likeliest to fail first, and each wave runs first the batches that excluded the most "
    "settings before it. The certified settings are the same; the settings that fail cost fewer closed loops.":
    "Comment la phase 2 ordonne son travail. L'ordre appris fait passer les survivants par vagues de %1, "
    "d'abord ceux qu'un classifieur des verdicts déjà rendus juge les plus susceptibles d'échouer, et chaque vague "
    "passe d'abord les lots qui ont exclu le plus de réglages avant elle. Les réglages certifiés sont les mêmes ; "
    "ceux qui échouent coûtent moins de boucles fermées.",
    "violation": "violation", "budget dev_acc*tau_u": "budget dev_acc*tau_u",
    "Component": "Composante", "Lower bound": "Borne inférieure", "Upper bound": "Borne supérieure",
    "Shape sigma": "Forme sigma", "kappa (updating period / tau)": "kappa (période de mise à jour / tau)",
    "mu_d (prediction precision)": "mu_d (précision de prédiction)", "N_pred (horizon)": "N_pred (horizon)",
    "n_ctr (control instants)": "n_ctr (instants de commande)", "rho_f (terminal weight)": "rho_f (poids terminal)",
    "rho_cstr (constraint weight)": "rho_cstr (poids des contraintes)",
    "max_iter (solver iterations)": "max_iter (itérations du solveur)",
    "n_ctr rises from n_ctr_min to N_pred(alpha)": "n_ctr croît de n_ctr_min à N_pred(alpha)",
    "Interpolate rho_f and rho_cstr on a log scale": "Interpoler rho_f et rho_cstr en échelle logarithmique",
    "Sample candidates": "Tirer des candidats", "Show shapes": "Afficher les formes", "Curves of": "Courbes de",
    "sampled candidates for": "candidats tirés pour",
    "pi_i(alpha), each normalised to its range": "pi_i(alpha), chacune normalisée sur son intervalle",
    "Bounds and shapes": "Bornes et formes", "%1(alpha) for %2 sampled candidates": "%1(alpha) pour %2 candidats tirés",
    "thread CPU time": "temps CPU du fil", "wall time (as in the paper)": "temps réel écoulé (comme l'article)",
    "deterministic model": "modèle déterministe", "Gauss-Newton": "Gauss-Newton",
    "limited-memory (Ipopt)": "mémoire limitée (Ipopt)",
    "Worker processes (Ipopt cannot run in two threads of one process)":
        "Processus de calcul (Ipopt ne peut pas tourner dans deux fils d'un même processus)",
    "Candidates N_trials": "Candidats N_trials", "Scenario batches nb": "Lots de scénarios nb",
    "Scenarios per batch nsb": "Scénarios par lot nsb", "Contraction gamma": "Contraction gamma",
    "Allowed violation c_max": "Violation admise c_max", "Target speed-up dev_acc": "Accélération de la cible dev_acc",
    "Scenario duration T [s]": "Durée d'un scénario T [s]", "Alpha precision eps": "Précision sur alpha eps",
    "Candidate seed": "Graine des candidats", "Scenario seed": "Graine des scénarios", "Clock": "Horloge",
    "Hessian": "Hessien", "Simulate this candidate": "Simuler ce candidat",
    "Runs the selected setting in closed loop on the scenarios of A0 and stores the trajectories":
        "Simule le réglage choisi en boucle fermée sur les scénarios de A0 et enregistre les trajectoires",
    "Simulating candidate %1 on %2 scenarios...": "Simulation du candidat %1 sur %2 scénarios...",
    "Candidate %1 simulated": "Candidat %1 simulé", "Simulate": "Simuler", "exact": "exact",
    "Phase 1 looks for": "La phase 1 cherche",
    " - they reached alpha = 1, the same setting for all, and it failed: on the Study tab, let phase 1 look for the largest admissible alpha":
        " - ils ont atteint alpha = 1, le même réglage pour tous, et il a échoué : dans l'onglet Étude, faites chercher à la phase 1 le plus grand alpha admissible",
    "largest real-time alpha (as in the paper)": "le plus grand alpha temps réel (comme l'article)",
    "largest admissible alpha": "le plus grand alpha admissible",
    "What phase 1 looks for on A0. On a fast device the paper's search stops every candidate at alpha = 1, the same setting for all; the admissible search backs off to a cheaper alpha that also keeps the constraints and the contraction.":
        "Ce que la phase 1 cherche sur A0. Sur une cible rapide, la recherche de l'article arrête chaque candidat à alpha = 1, le même réglage pour tous ; la recherche admissible recule vers un alpha moins coûteux qui respecte aussi les contraintes et la contraction.",
    "Draw the solver per candidate (design component)": "Tirer le solveur de chaque candidat (composante de réglage)", "Solver": "Solveur", "Ipopt (as in the paper)": "Ipopt (comme l'article)",
    "fast dense solver (thread-safe)": "solveur dense rapide (sûr en parallèle)",
    "Worker processes for Ipopt (it cannot run in two threads of one process), threads for the fast solver":
        "Processus de calcul pour Ipopt (il ne peut pas tourner dans deux fils d'un processus), fils pour le solveur rapide", "Jobs": "Processus", "Study settings": "Paramètres de l'étude",
    "conservative (unrounded K)": "prudente (K non arrondi)", "paper's Table I": "table I de l'article",
    "exact binomial": "binomiale exacte", "Size the batches from (eta, delta)": "Dimensionner les lots depuis (eta, delta)",
    "Failure probability eta": "Probabilité d'échec eta", "Confidence parameter delta": "Paramètre de confiance delta",
    "Admitted failures r": "Échecs admis r", "Bound": "Borne", "Scenarios needed": "Scénarios nécessaires",
    "Current sizes give": "Les tailles actuelles donnent", "Certification (paper Table I)": "Certification (table I de l'article)",
    "%1 scenarios": "%1 scénarios",
    "Certified controller as C code (a directory)": "Contrôleur certifié en code C (un répertoire)",
    "Candidate %1 was certified with Ipopt, which cannot be exported as dependency-free code. Certify it again with the fast solver (a new study of this project, on the same scenarios), then export that?":
        "Le candidat %1 a été certifié avec Ipopt, qui ne s'exporte pas en code sans dépendance. Le certifier à nouveau avec le solveur rapide (une nouvelle étude de ce projet, sur les mêmes scénarios), puis exporter celle-ci ?",
    "Study %1": "Étude %1",
    "%1: wait for the running job (%2) to finish, or cancel it": "%1 : attendez la fin de la tâche en cours (%2), ou annulez-la",
    "Calibrate": "Étalonner", "Calibrating this machine (%1 solver)": "Étalonnage de cette machine (solveur %1)",
    "This machine has no profile for this problem yet: calibrating it first (once; it is cached), then the study runs":
        "Cette machine n'a pas encore de profil pour ce problème : étalonnage d'abord (une fois ; il est mis en cache), puis l'étude démarre",
    "Calibrating this machine...": "Étalonnage de cette machine...",
    "Calibration cancelled": "Étalonnage annulé", "Calibration failed: %1": "Échec de l'étalonnage : %1",
    "This machine's %1 profile: worst solve predicted within %2 % (p95), margin %3; %4":
        "Profil %1 de cette machine : pire résolution prédite à %2 % près (p95), marge %3 ; %4",
    "not cached": "non mis en cache", "cached in %1": "en cache dans %1", "Re-certify": "Recertifier",
    "The study modelled its device; this machine has no profile for the fast solver yet: calibrate it first (Study > Target device > Calibrate).":
        "L'étude modélisait son matériel ; cette machine n'a pas encore de profil pour le solveur rapide : étalonnez-la d'abord (Étude > Matériel cible > Étalonner).",
    "Simulating candidate %1": "Simulation du candidat %1", "Quit": "Quitter",
    "%1 is running. Cancel it and quit? (Everything finished is in the project file; a study resumes.)":
        "%1 est en cours. L'annuler et quitter ? (Tout ce qui est terminé est dans le fichier de projet ; une étude reprend.)",
    "this machine, its profile (calibrated once, then cached)": "cette machine, son profil (étalonné une fois, puis en cache)",
    "this machine, timed by the clock": "cette machine, chronométrée par l'horloge",
    "A device profile (mpctuner calibrate) models the solve times of a device: the verdicts are then the same on every machine and under any load, and dev_acc is relative to that device. By default this machine's own profile, measured once per problem and solver, as the command line does.":
        "Un profil de matériel (mpctuner calibrate) modélise les temps de résolution d'un matériel : les verdicts sont alors les mêmes sur toute machine et sous toute charge, et dev_acc est relatif à ce matériel. Par défaut, le profil de cette machine, mesuré une fois par problème et par solveur, comme en ligne de commande.",
    "Calibrate this machine": "Étalonner cette machine",
    "Lower / upper bound": "Borne inférieure / supérieure", "Shape": "Forme",
    ", 1 distinct setting": ", 1 réglage distinct", ", %1 distinct settings": ", %1 réglages distincts",
    "Why, per batch": "Pourquoi, par lot", "excluded in the batch": "exclus dans le lot",
    "numerical failure": "échec numérique",
    "Preset": "Préréglage", "Recommended": "Recommandé", "Paper (Sec. V)": "Article (sect. V)",
    "The fast solver and the admissible alpha search: on PVTOL about a minute for the paper-scale study, with useful settings (the command line's defaults)":
        "Le solveur rapide et la recherche d'alpha admissible : sur le PVTOL environ une minute pour l'étude à l'échelle de l'article, avec des réglages utiles (les valeurs par défaut de la ligne de commande)",
    "Ipopt and the largest real-time-feasible alpha, as in the paper": "Ipopt et le plus grand alpha réalisable en temps réel, comme dans l'article",
    "Measure this machine running this problem's solver path (a job with progress; the profile is cached and selected)":
        "Mesurer cette machine sur le chemin de résolution de ce problème (une tâche avec progression ; le profil est mis en cache et choisi)",
    "Export the controller into": "Exporter le contrôleur dans", "File or directory": "Fichier ou répertoire",
    "Choose a file (a directory for the controller) to export to.":
        "Choisissez un fichier (un répertoire pour le contrôleur) de destination.",
    "%1 x %2 = %3 scenarios: with confidence %4, failure probability <= %5 (no failure admitted)":
        "%1 x %2 = %3 scénarios : avec une confiance %4, probabilité d'échec <= %5 (aucun échec admis)",
    "Follow the run": "Suivre le calcul",
    "While a study runs, show a closed loop it has just simulated (4 times a second; studies in worker processes, Ipopt with several jobs, show none)":
        "Pendant une étude, montrer une boucle fermée qu'elle vient de simuler (4 fois par seconde ; les études en processus séparés, Ipopt avec plusieurs tâches, n'en montrent pas)",
    "Scenarios (select several to overlay; Ctrl+click candidates in the table to compare them)":
        "Scénarios (en choisir plusieurs pour les superposer ; Ctrl+clic sur des candidats du tableau pour les comparer)",
    "live: batch %1, scenario %2": "en direct : lot %1, scénario %2",
    "Parallel coordinates": "Coordonnées parallèles",
    "pi of every candidate (green admissible; excluded: orange real-time, red constraints, purple contraction, grey failure). Drag along an axis to filter the table":
        "pi de chaque candidat (vert admissible ; exclus : orange temps réel, rouge contraintes, violet contraction, gris échec). Glisser le long d'un axe pour filtrer le tableau",
    "lower bound 0, upper bound 1 (penalties on a log scale)":
        "borne inférieure 0, borne supérieure 1 (pénalités en échelle log)",
    "brush": "sélection",
    # Conditions, the long run, the study list, bounds, unsaved edits (2026-12-19).
    "real-time": "temps réel", "constraints": "contraintes", "contraction": "contraction",
    "does not settle": "ne se stabilise pas", "settled": "stabilisé",
    "Show this flow tab (0-3).": "Afficher cet onglet du flux (0-3).",
    "Show this results tab (0-5).": "Afficher cet onglet des résultats (0-5).",
    "Compare these two studies of the project.": "Comparer ces deux études du projet.",
    "alpha": "alpha", "(pi_i - lower) / (upper - lower)": "(pi_i - borne inf.) / (borne sup. - borne inf.)",
    "%1 s": "%1 s", "%1 min %2 s": "%1 min %2 s",
    "JSON (*.json)": "JSON (*.json)", "C header (*.h)": "En-tête C (*.h)", "CSV (*.csv)": "CSV (*.csv)",
    "\n\nEverything evaluated so far is in the project file; Study > Resume continues.":
        "\n\nTout ce qui a été évalué est dans le fichier de projet ; Étude > Reprendre poursuit.",
    "Studies": "Études",
    "the problem has errors": "le problème contient des erreurs",
    "Run the study (F5)": "Lancer l'étude (F5)", "Run is disabled: %1": "Lancement impossible : %1",
    "Untitled projects with studies from earlier sessions: %1 (File > Open recent)":
        "Projets sans nom contenant des études de sessions précédentes : %1 (Fichier > Projets récents)",
    "Show study": "Afficher l'étude",
    "The problem has changes that are not in the project. Save them first?":
        "Le problème a des modifications absentes du projet. Les enregistrer d'abord ?",
    "This study may run up to %1 closed loops (%2 candidates, %3 x %4 scenarios), hours to days of computing. Run it?":
        "Cette étude peut simuler jusqu'à %1 boucles fermées (%2 candidats, %3 x %4 scénarios), des heures à des jours de calcul. La lancer ?",
    "pi of every candidate (green admissible; excluded: orange real-time, red constraints, purple contraction, blue does not settle, grey failure). Drag along an axis to filter the table":
        "pi de chaque candidat (vert admissible ; exclus : orange temps réel, rouge contraintes, violet contraction, bleu ne se stabilise pas, gris échec). Faites glisser le long d'un axe pour filtrer le tableau",
    "%v / %m": "%v / %m",
    "The closed loops of candidate %1 cannot be shown: %2": "Les boucles fermées du candidat %1 ne peuvent pas être affichées : %2",
    " - the cost / load front (Study tab, alpha search) also tries cheaper settings":
        " - le front coût / charge (onglet Étude, recherche d'alpha) essaie aussi des réglages moins coûteux",
    "in phase 1 (the dichotomy on A0)": "en phase 1 (la dichotomie sur A0)",
    "after batch %1 of %2": "après le lot %1 sur %2",
    "Study %1, %2 %3: %4 surviving so far (their costs over the batches they passed), %5 excluded, of %6 candidates; %7 evaluations stored. Resume continues from there without running them again.":
        "Étude %1, %2 %3 : %4 encore en lice (leur coût sur les lots réussis), %5 exclus, sur %6 candidats ; %7 évaluations enregistrées. Reprendre continue à partir de là sans les refaire.",
    "not finished (running, or stopped without a word)": "non terminée (en cours, ou arrêtée sans prévenir)",
    "interrupted": "interrompue", "Certificate: %1": "Certificat : %1",
    "Paused": "En pause", "Running": "En cours",
    "%1: phase %2, batch %3/%4, %5 evaluations, %6 excluded, %7 s elapsed%8":
        "%1 : phase %2, lot %3/%4, %5 évaluations, %6 exclus, %7 s écoulées%8",
    "Paused: phase 1 (dichotomy on A0)": "En pause : phase 1 (dichotomie sur A0)",
    "t_solver [ms]": "t_solveur [ms]", "J_ol": "J_ol", "min": "min", "max": "max", "c_max": "c_max",
    "t [s]": "t [s]", "x": "x", "u": "u", "max_i max(0, c_i)": "max_i max(0, c_i)", "ms": "ms",
    "sigma > 0: pi rises slowly then fast (alpha^sigma); sigma < 0: fast then slowly":
        "sigma > 0 : pi monte lentement puis vite (alpha^sigma) ; sigma < 0 : vite puis lentement",
    "sigma_max": "sigma_max", "Reset bounds": "Réinitialiser les bornes",
    "The bounds and shapes of the defaults (the Recommended preset)":
        "Les bornes et les formes par défaut (le préréglage Recommandé)",
    "%1: the lower bound %2 is above the upper bound %3": "%1 : la borne inférieure %2 dépasse la borne supérieure %3",
    "%1: a log scale needs a positive lower bound": "%1 : une échelle logarithmique exige une borne inférieure positive",
    "Started (UTC)": "Début (UTC)", "Problem": "Problème", "Differs from the defaults": "Diffère des valeurs par défaut",
    "Status": "État", "Certified": "Certifiés", "Distinct": "Distincts", "Time": "Durée",
    "Settings that passed every scenario (so far, for a study that did not finish)":
        "Réglages qui ont réussi tous les scénarios (jusqu'ici, pour une étude non terminée)",
    "Distinct settings among them (several candidates can reach one setting)":
        "Réglages distincts parmi eux (plusieurs candidats peuvent aboutir au même réglage)",
    "Wall time over all the sessions that ran it": "Temps écoulé sur toutes les sessions qui l'ont exécutée",
    "Compare the two selected": "Comparer les deux sélectionnées",
    "Select two studies (Ctrl+click) to overlay their fronts and exclusion curves":
        "Sélectionnez deux études (Ctrl+clic) pour superposer leurs fronts et leurs courbes d'exclusion",
    "Certified fronts": "Fronts certifiés", "Excluded after each batch": "Exclus après chaque lot",
    "Select two studies and press Compare.": "Sélectionnez deux études et appuyez sur Comparer.",
    "Click a study to show it; select two to compare them.":
        "Cliquez sur une étude pour l'afficher ; sélectionnez-en deux pour les comparer.",
    "(cannot be read)": "(illisible)", "(the defaults)": "(les valeurs par défaut)", " (+%1 more)": " (+%1 autres)",
    "%1 so far": "%1 jusqu'ici", "study %1": "étude %1", "%1, its settings": "%1, ses réglages",
    "load: worst solve time / budget": "charge : pire temps de résolution / budget",
    "mean closed-loop cost": "coût moyen en boucle fermée",
    "excluded [% of candidates]": "exclus [% des candidats]",
    "problem: %1 / %2 (other texts)": "problème : %1 / %2 (textes différents)",
    "Studies %1 / %2: the same options and problem.": "Études %1 / %2 : mêmes options et même problème.",
    "Studies %1 / %2 differ in:\n%3": "Les études %1 / %2 diffèrent par :\n%3",
    "until it settles (long run)": "jusqu'à stabilisation (long terme)",
    "one window T (as in the paper)": "une fenêtre T (comme dans l'article)",
    "How long each closed loop runs and what it must show. Long run: until it settles as the problem's [settle] section says (by its T_max), its open-loop cost contracting by gamma over every window T until then; the cost ranks the whole loop. The paper's: one window T, J_ol(m) <= gamma J_ol(1), the cost over [0, T]; a setting that passes may diverge later.":
        "Durée de chaque boucle fermée et ce qu'elle doit montrer. Long terme : jusqu'à stabilisation selon la section [settle] du problème (avant son T_max), le coût en boucle ouverte se contractant de gamma sur chaque fenêtre T jusque-là ; le coût classe toute la boucle. Celui de l'article : une fenêtre T, J_ol(m) <= gamma J_ol(1), le coût sur [0, T] ; un réglage qui réussit peut diverger ensuite.",
    "The fast solver, the cost / load front and the long run: on PVTOL about a minute for the paper-scale study, with a choice of certified settings (the command line's defaults)":
        "Le solveur rapide, le front coût / charge et le long terme : sur PVTOL environ une minute pour l'étude à l'échelle de l'article, avec un choix de réglages certifiés (les valeurs par défaut de la ligne de commande)",
    "Closed loops run": "Boucles fermées simulées", "Contraction window T [s]": "Fenêtre de contraction T [s]",
    "Target device": "Cible", "%1 (%2 solver, margin %3)": "%1 (solveur %2, marge %3)",

    "<b>MPC Tuner Workbench</b> %1<p>Chooses the implementation parameters of a nonlinear MPC controller (updating period, prediction precision, horizon, control parameterization, penalties, iteration limit) so that it is real-time feasible on a target device, keeps its constraints and contracts, certified over random scenarios.<p>Method: M. Alamir, <i>A real-time NMPC tuning package</i> (the tractable sigma/alpha algorithm, Sec. III).":
        "<b>MPC Tuner Workbench</b> %1<p>Choisit les paramètres d'implémentation d'un contrôleur MPC non linéaire (période de mise à jour, précision de prédiction, horizon, paramétrisation de la commande, pénalités, limite d'itérations) pour qu'il tienne le temps réel sur une cible, respecte ses contraintes et se contracte, certifié sur des scénarios aléatoires.<p>Méthode : M. Alamir, <i>A real-time NMPC tuning package</i> (l'algorithme sigma/alpha, sect. III).",

    "finished": "terminée", "running or stopped": "en cours ou arrêtée",
    "t [%1]": "t [%1]", "ms of computation": "ms de calcul",
    "Contraction window T (the document's time unit)": "Fenêtre de contraction T (unité de temps du document)",

    "Candidate index (sigma drawn in this order; the front's further settings after them)":
        "Indice du candidat (sigma tirés dans cet ordre ; les réglages supplémentaires du front ensuite)",
    "admissible: passed every scenario so far; excluded: failed one":
        "admissible : a réussi tous les scénarios jusqu'ici ; exclu : en a échoué un",
    "How many candidates of the study are this same setting": "Combien de candidats de l'étude sont ce même réglage",
    "The NMPC solver the candidate runs": "Le solveur NMPC qu'utilise le candidat",
    "Plant sampling periods per controller update": "Périodes d'échantillonnage du procédé par mise à jour du contrôleur",
    "Updating period kappa tau, in seconds": "Période de mise à jour kappa tau, en secondes",
    "RK4 sub-steps per prediction step (from mu_d)": "Sous-pas RK4 par pas de prédiction (selon mu_d)",
    "Prediction steps of tau_u": "Pas de prédiction de tau_u",
    "Prediction horizon N_pred tau_u, in seconds": "Horizon de prédiction N_pred tau_u, en secondes",
    "Control blocks (degrees of freedom per control)": "Blocs de commande (degrés de liberté par commande)",
    "Terminal penalty weight": "Poids de la pénalité terminale",
    "Soft-constraint penalty weight": "Poids de la pénalité des contraintes souples",
    "Solver iteration limit per update": "Limite d'itérations du solveur par mise à jour",
    "alpha_hat: where on the sigma curve the candidate sits (0 cheapest, 1 most precise)":
        "alpha_hat : position du candidat sur la courbe sigma (0 le moins coûteux, 1 le plus précis)",
    "Mean closed-loop cost over the scenarios passed (the problem's stage cost)":
        "Coût moyen en boucle fermée sur les scénarios réussis (le coût d'étape du problème)",
    "Worst real-time indicator: solve time / budget - 1 (<= 0 holds)":
        "Pire indicateur temps réel : temps de résolution / budget - 1 (tenu si <= 0)",
    "Worst contraction indicator (<= 0 holds)": "Pire indicateur de contraction (tenu si <= 0)",
    "Worst constraint violation max_i max(0, c_i) (<= c_max holds)":
        "Pire violation des contraintes max_i max(0, c_i) (tenue si <= c_max)",
    "Why and where it was excluded": "Pourquoi et où il a été exclu",
    "Candidate %1 (%2 solver)\n%3\ncost %4, load %5 (worst solve time / budget)":
        "Candidat %1 (solveur %2)\n%3\ncoût %4, charge %5 (pire temps de résolution / budget)",

    "The certified controller is in %1 (make there builds it and its replay; see its README.md)":
        "Le contrôleur certifié est dans %1 (make y construit le contrôleur et son rejeu ; voir son README.md)",
    "Exported to %1": "Exporté vers %1",

    "The longer closed loops are drawn over the stored ones": "Les boucles fermées plus longues sont tracées par-dessus celles enregistrées",
    "Simulation cancelled": "Simulation annulée", "Simulation failed: %1": "Échec de la simulation : %1",
    "Simulate for longer": "Simuler plus longtemps",
    "Simulating candidate %1 for %2 s...": "Simulation du candidat %1 sur %2 s...",
    "Simulating %1 candidates for %2 s...": "Simulation de %1 candidats sur %2 s...",
    "Simulating for %1 s": "Simulation sur %1 s", " s": " s",
    "How long \"Simulate for longer\" runs the selected candidates' closed loops on the chosen scenario (by default 10 T, or twice the problem's T_max in the long run)":
        "Durée pendant laquelle « Simuler plus longtemps » fait tourner les boucles fermées des candidats choisis sur le scénario choisi (par défaut 10 T, ou deux fois le T_max du problème en long terme)",
    "Runs the selected candidates on the chosen scenario for the time beside, as a job, and draws those closed loops over the stored ones":
        "Simule les candidats choisis sur le scénario choisi pendant la durée indiquée, comme une tâche, et trace ces boucles fermées par-dessus celles enregistrées",
    "Run for longer:": "Simuler plus longtemps :", " (to %1 s)": " (jusqu'à %1 s)",

    "same": "identiques", "x%1": "x%1",
    "%1 candidates of this study are this same setting (their sigma reach the same effective pi)":
        "%1 candidats de cette étude sont ce même réglage (leurs sigma donnent le même pi effectif)",
    "One row per distinct setting": "Une ligne par réglage distinct",
    "Several sigma can reach the same setting (the integer components round alike, or every component at its bound): show each once; the column \"same\" says how many candidates it stands for":
        "Plusieurs sigma peuvent donner le même réglage (les composantes entières s'arrondissent pareil, ou chaque composante est à sa borne) : chacun n'est montré qu'une fois ; la colonne « identiques » dit combien de candidats il représente",
    " (1 distinct setting in all)": " (1 réglage distinct en tout)",
    " (%1 distinct settings in all)": " (%1 réglages distincts en tout)",
    "budget": "budget",

    "This machine has no %1 profile for this problem yet: calibrating it first (once; it is cached), then the study runs":
        "Cette machine n'a pas encore de profil %1 pour ce problème : elle est d'abord étalonnée (une fois ; le profil est mis en cache), puis l'étude s'exécute",
    "Calibration cancelled; nothing was stored": "Étalonnage annulé ; rien n'a été enregistré",
    "selected": "sélectionné",
    "Select a candidate in the table, the trade-off chart or the parallel coordinates to see its closed loops.":
        "Choisissez un candidat dans le tableau, le graphique de compromis ou les coordonnées parallèles pour voir ses boucles fermées.",
    "Candidate %1 has no stored closed loops: Simulate this candidate runs them on the scenarios of A0.":
        "Le candidat %1 n'a pas de boucles fermées enregistrées : Simuler ce candidat les calcule sur les scénarios de A0.",
    "Candidate %1: its closed loops are stored when the study ends.":
        "Candidat %1 : ses boucles fermées sont enregistrées à la fin de l'étude.",
    "a closed loop the study has just simulated": "une boucle fermée que l'étude vient de simuler",
    "candidate %1 (%2)": "candidat %1 (%2)", "candidate %1": "candidat %1",
    ": x0 = %1": " : x0 = %1", ", p = %1": ", p = %1", ", q = %1": ", q = %1",
    "%1 scenarios overlaid (tagged [n])": "%1 scénarios superposés (marqués [n])",
    "%1 on %2": "%1 sur %2", "modelled": "modélisé", "measured": "mesuré",

    # the loop as deployed
    "at the next update, from the predicted state (real time)": "à la mise à jour suivante, depuis l'état prédit (temps réel)",
    "at the next update, from the measured state": "à la mise à jour suivante, depuis l'état mesuré",
    "at once (as in the paper)": "aussitôt (comme dans l'article)",
    "Control applied": "Commande appliquée",
    "When a solve's control reaches the plant. A real-time controller computes during the updating period and applies its result at the next instant, holding the control it committed meanwhile; it then optimises from the state it predicts there. The paper's loop applies it at once, as if the solve took no time: a setting certified so may diverge on the target.": "Quand la commande d'une résolution atteint le procédé. Un contrôleur temps réel calcule pendant la période de mise à jour et applique son résultat à l'instant suivant, en maintenant entre-temps la commande engagée ; il optimise alors depuis l'état qu'il y prédit. La boucle de l'article l'applique aussitôt, comme si la résolution ne prenait aucun temps : un réglage certifié ainsi peut diverger sur la cible.",
    "Meet the document's noise, disturbances and set-point steps": "Subir le bruit, les perturbations et les échelons de consigne du document",
    "What the problem's [scenario.noise], [scenario.d] and [scenario.q_steps] declare, drawn per scenario: the controller sees the state with noise and does not know the disturbances, and every loop must settle again after each step. Off: the paper's loop (the exact state, nominal disturbances, constant set-points). Edit them in the problem and run again to see what they change.": "Ce que déclarent [scenario.noise], [scenario.d] et [scenario.q_steps] du problème, tiré par scénario : le contrôleur voit l'état bruité et ne connaît pas les perturbations, et chaque boucle doit se stabiliser de nouveau après chaque échelon. Désactivé : la boucle de l'article (l'état exact, les perturbations nominales, des consignes constantes). Modifiez-les dans le problème et relancez pour voir ce qu'ils changent.",
    " measured": " mesuré", " (disturbance)": " (perturbation)",
    "each solve's control applied at once (no computation delay)": "la commande de chaque résolution appliquée aussitôt (sans délai de calcul)",
    "each solve's control applied at the next updating instant, the controller optimising from the state it predicts there": "la commande de chaque résolution appliquée à l'instant de mise à jour suivant, le contrôleur optimisant depuis l'état qu'il y prédit",
    "each solve's control applied at the next updating instant, optimised from the state measured before": "la commande de chaque résolution appliquée à l'instant de mise à jour suivant, optimisée depuis l'état mesuré avant",
    ", with the problem's measurement noise, disturbances and set-point steps": ", avec le bruit de mesure, les perturbations et les échelons de consigne du problème",
    "every admissible setting passed all %1 scenarios (%2, every solve within dev_acc tau_u (dev_acc = %3), every constraint violation at most c_max = %4, %5); with confidence %6, its failure probability is at most %7 (%8 bound, N_trials = %9, r = %10)": "chaque réglage admissible a passé les %1 scénarios (%2, chaque résolution en moins de dev_acc tau_u (dev_acc = %3), chaque violation de contrainte d'au plus c_max = %4, %5) ; avec une confiance de %6, sa probabilité d'échec est d'au plus %7 (borne %8, N_trials = %9, r = %10)",
    "PVTOL as deployed (noise, an unknown force, a set-point step)": "PVTOL tel que déployé (bruit, une force inconnue, un échelon de consigne)",
    "Cart-pole (an unstable open loop)": "Pendule sur chariot (une boucle ouverte instable)",
    "Kinematic car (driven to a point)": "Voiture cinématique (conduite jusqu'à un point)",
    "Furnace (slow, in minutes)": "Four (lent, en minutes)",
    # core's phrases (context Phrase: core/base/Phrase.h)
    ", ": ", ", "%1 %2": "%1 %2", "%1%2": "%1%2", "%1: %2": "%1 : %2",
    "the study's window T": "la fenêtre T de l'étude",
    "%1: a step of %2 at %3%4": "%1 : un échelon de %2 à %3%4",
    "%1: %2 every %3%4": "%1 : %2 toutes les %3%4",
    "each solve's control applied at the instant it was computed for (no computation delay)": "la commande de chaque résolution appliquée à l'instant pour lequel elle a été calculée (sans délai de calcul)",
    "each solve's control applied at the next updating instant, optimised from the state measured one updating period before": "la commande de chaque résolution appliquée à l'instant de mise à jour suivant, optimisée depuis l'état mesuré une période de mise à jour plus tôt",
    "%1, the state measured exactly": "%1, l'état mesuré exactement",
    "%1, the state measured with noise (%2)": "%1, l'état mesuré avec du bruit (%2)",
    "%1, disturbances the controller does not know (%2; it predicts with their nominal values)": "%1, des perturbations que le contrôleur ne connaît pas (%2 ; il prédit avec leurs valeurs nominales)",
    "%1, %2 set-point step (%3, each %4%5 after the one before), the loop settling again after each": "%1, %2 échelon de consigne (%3, chacun %4%5 après le précédent), la boucle se stabilisant de nouveau après chacun",
    "%1, %2 set-point steps (%3, each %4%5 after the one before), the loop settling again after each": "%1, %2 échelons de consigne (%3, chacun %4%5 après le précédent), la boucle se stabilisant de nouveau après chacun",
    "every solve within dev_acc tau_u (dev_acc = %1), every constraint violation at most c_max = %2, %3": "chaque résolution en moins de dev_acc tau_u (dev_acc = %1), chaque violation de contrainte d'au plus c_max = %2, %3",
    "over the paper's window T = %1%2: J_ol(m) <= gamma J_ol(1) with gamma = %3, %4": "sur la fenêtre de l'article T = %1%2 : J_ol(m) <= gamma J_ol(1) avec gamma = %3, %4",
    "each closed loop settled by T_max = %1%2 after the start and after every step (%3) and stayed so until the next, its open-loop cost contracting by gamma = %4 over the first %5%2 window after the start and after each set-point step, %6": "chaque boucle fermée stabilisée avant T_max = %1%2 après le départ et après chaque échelon (%3) et restée ainsi jusqu'au suivant, son coût en boucle ouverte se contractant d'un facteur gamma = %4 sur la première fenêtre de %5%2 après le départ et après chaque échelon de consigne, %6",
    "each closed loop settled by T_max = %1%2 (%3), its open-loop cost contracting by gamma = %4 over every %5%2 window until then, %6": "chaque boucle fermée stabilisée avant T_max = %1%2 (%3), son coût en boucle ouverte se contractant d'un facteur gamma = %4 sur chaque fenêtre de %5%2 jusque-là, %6",
    "exact": "exacte", "paper": "de l'article",
    ": every setting that entered phase 2 (the front search certifies several per sigma) and each sigma that gave none": " : chaque réglage entré en phase 2 (la recherche de front en certifie plusieurs par sigma) et chaque sigma qui n'en a donné aucun",
    "every admissible setting passed all %1 scenarios (%2); with confidence %3, its failure probability is <= %4 (%5 bound, N_trials = %6%7, r = %8)": "chaque réglage admissible a passé les %1 scénarios (%2) ; avec une confiance de %3, sa probabilité d'échec est d'au plus %4 (borne %5, N_trials = %6%7, r = %8)",
    "Ipopt": "Ipopt",
    "Candidate %1 was certified with %2, which cannot be exported as dependency-free code. Certify it again with the fast solver (a new study of this project, on the same scenarios), then export that?": "Le candidat %1 a été certifié avec %2, qui ne s'exporte pas en code sans dépendance. Le certifier de nouveau avec le solveur rapide (une nouvelle étude de ce projet, sur les mêmes scénarios), puis exporter celle-ci ?",
    # the project controller's
    "Re-certification": "Re-certification", "Simulating candidate %1...": "Simulation du candidat %1...",
    "Study": "Étude", "a job is running": "une tâche est en cours", "no project is open": "aucun projet n'est ouvert",
    "Simulating candidate %1": "Simulation du candidat %1", "Simulating for %1": "Simulation sur %1",
    "Calibrating this machine (%1 solver)": "Calibrage de cette machine (solveur %1)",

}

def main(path):
    tree = ET.parse(path)
    done = 0
    for msg in tree.iter("message"):
        src = msg.findtext("source")
        tr = msg.find("translation")
        if tr is not None and tr.get("type") in ("vanished", "obsolete"):
            continue  # no longer in the sources: left as lupdate marked it
        if src in FR and tr is not None:
            tr.text = FR[src]
            tr.attrib.pop("type", None)
            done += 1
        elif src is not None and src.startswith("%n error") and tr is not None:
            tr.attrib.pop("type", None)
            for n in list(tr):
                tr.remove(n)
            for form in ("%n erreur", "%n erreurs"):
                ET.SubElement(tr, "numerusform").text = form
            done += 1
    tree.write(path, encoding="utf-8", xml_declaration=True)
    print(f"{done} translations set")

main(sys.argv[1] if len(sys.argv) > 1 else "translations/mpctuner_fr.ts")
