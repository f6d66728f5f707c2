/*  Vectors the engine of main 18598e4 does not run (measured with
    test/test_indigolog_vectors.pl): blocked_vector(Id, Interpreter, What).
    What names the construct the vector exercises, then why the present
    engine stops (`now: ...`).  Delete a fact when its vector passes.
*/

blocked_vector(lift_basic, main, 'pi/some over atom variables, procedures as conditions; now: directive rejected').
blocked_vector(lift_basic, vanilla, 'pi/some over atom variables, procedures as conditions; now: no --vanilla').
blocked_vector(lift_smart, main, 'search/1 (depth-first, first execution); now: directive rejected').
blocked_vector(lift_smart, vanilla, 'search/1 (depth-first, first execution); now: no --vanilla').
blocked_vector(lift_dumb, main, 'online commitment (no backtracking over executed steps); now: directive rejected').
blocked_vector(lift_dumb, vanilla, 'online commitment (no backtracking over executed steps); now: no --vanilla').
blocked_vector(robot, main, 'prioritized_interrupts, interrupt/2, interrupt/3 with --exog; now: no --exog').
blocked_vector(robot, vanilla, 'prioritized_interrupts, interrupt/2, interrupt/3 with --exog; now: no --vanilla').
blocked_vector(robot_quiet, main, 'prioritized_interrupts ending in stop_interrupts; now: execute/2 clause rejected').
blocked_vector(robot_quiet, vanilla, 'prioritized_interrupts ending in stop_interrupts; now: no --vanilla').
blocked_vector(suppose, main, 'sim/1; now: execute/2 clause rejected').
blocked_vector(suppose, vanilla, 'sim/1; now: no --vanilla').
blocked_vector(until_fire, main, 'stop_interrupts inside an interrupt, --exog; now: no --exog').
blocked_vector(until_fire, vanilla, 'stop_interrupts inside an interrupt, --exog; now: no --vanilla').
blocked_vector(plain_main, vanilla, 'plain Golog; now: no --vanilla').
blocked_vector(plain_recursive, vanilla, 'plain Golog; now: no --vanilla').
blocked_vector(plain_stuck, main, 'online execution (prints what was executed, then no execution); now: wrong output (exit 1)').
blocked_vector(plain_stuck, vanilla, 'online execution (prints what was executed, then no execution); now: no --vanilla').
blocked_vector(paper_names, main, 'causal_val/4, prim_action with an unbound argument; now: non-ground action declaration rejected').
blocked_vector(paper_names, vanilla, 'causal_val/4, prim_action with an unbound argument; now: no --vanilla').
blocked_vector(c_seq, main, 'seq; now: execute/2 clause rejected').
blocked_vector(c_seq, vanilla, 'seq; now: no --vanilla').
blocked_vector(c_seq_improper, main, 'seq_improper; now: execute/2 clause rejected').
blocked_vector(c_seq_improper, vanilla, 'seq_improper; now: no --vanilla').
blocked_vector(c_seq_empty, main, 'seq_empty; now: execute/2 clause rejected').
blocked_vector(c_seq_empty, vanilla, 'seq_empty; now: no --vanilla').
blocked_vector(c_test, main, 'test; now: execute/2 clause rejected').
blocked_vector(c_test, vanilla, 'test; now: no --vanilla').
blocked_vector(c_test_fails, main, 'test_fails; now: execute/2 clause rejected').
blocked_vector(c_test_fails, vanilla, 'test_fails; now: no --vanilla').
blocked_vector(c_ndet, main, 'ndet; now: execute/2 clause rejected').
blocked_vector(c_ndet, vanilla, 'ndet; now: no --vanilla').
blocked_vector(c_ndet_commits, main, 'ndet_commits; now: execute/2 clause rejected').
blocked_vector(c_ndet_commits, vanilla, 'ndet_commits; now: no --vanilla').
blocked_vector(c_pi_var, main, 'pi_var; now: execute/2 clause rejected').
blocked_vector(c_pi_var, vanilla, 'pi_var; now: no --vanilla').
blocked_vector(c_pi_atom, main, 'pi_atom; now: execute/2 clause rejected').
blocked_vector(c_pi_atom, vanilla, 'pi_atom; now: no --vanilla').
blocked_vector(c_pi_atom_not_in_procs, main, 'pi_atom_not_in_procs; now: execute/2 clause rejected').
blocked_vector(c_pi_atom_not_in_procs, vanilla, 'pi_atom_not_in_procs; now: no --vanilla').
blocked_vector(c_pi_list, main, 'pi_list; now: execute/2 clause rejected').
blocked_vector(c_pi_sort, main, 'pi_sort; now: execute/2 clause rejected').
blocked_vector(c_star, main, 'star; now: execute/2 clause rejected').
blocked_vector(c_star, vanilla, 'star; now: no --vanilla').
blocked_vector(c_star_search, main, 'star_search; now: execute/2 clause rejected').
blocked_vector(c_if, main, 'if; now: execute/2 clause rejected').
blocked_vector(c_if, vanilla, 'if; now: no --vanilla').
blocked_vector(c_while, main, 'while; now: execute/2 clause rejected').
blocked_vector(c_while, vanilla, 'while; now: no --vanilla').
blocked_vector(c_for, main, 'for; now: execute/2 clause rejected').
blocked_vector(c_for_sort, main, 'for_sort; now: execute/2 clause rejected').
blocked_vector(c_conc, main, 'conc; now: execute/2 clause rejected').
blocked_vector(c_conc, vanilla, 'conc; now: no --vanilla').
blocked_vector(c_pconc, main, 'pconc; now: execute/2 clause rejected').
blocked_vector(c_pconc, vanilla, 'pconc; now: no --vanilla').
blocked_vector(c_iconc, main, 'iconc; now: execute/2 clause rejected').
blocked_vector(c_iconc, vanilla, 'iconc; now: no --vanilla').
blocked_vector(c_rconc, main, 'rconc; now: execute/2 clause rejected').
blocked_vector(c_rconc_list, main, 'rconc_list; now: execute/2 clause rejected').
blocked_vector(c_rrobin, main, 'rrobin; now: execute/2 clause rejected').
blocked_vector(c_atomic, main, 'atomic; now: execute/2 clause rejected').
blocked_vector(c_wndet, main, 'wndet; now: execute/2 clause rejected').
blocked_vector(c_wndet_search, main, 'wndet_search; now: execute/2 clause rejected').
blocked_vector(c_ndet_search, main, 'ndet_search; now: execute/2 clause rejected').
blocked_vector(c_ndet_search, vanilla, 'ndet_search; now: no --vanilla').
blocked_vector(c_rndet, main, 'rndet; now: execute/2 clause rejected').
blocked_vector(c_rpi, main, 'rpi; now: execute/2 clause rejected').
blocked_vector(c_rpi_sort, main, 'rpi_sort; now: execute/2 clause rejected').
blocked_vector(c_gexec, main, 'gexec; now: execute/2 clause rejected').
blocked_vector(c_achieve, main, 'achieve; now: execute/2 clause rejected').
blocked_vector(c_search, main, 'search; now: execute/2 clause rejected').
blocked_vector(c_search, vanilla, 'search; now: no --vanilla').
blocked_vector(c_search_first, main, 'search_first; now: execute/2 clause rejected').
blocked_vector(c_search_first, vanilla, 'search_first; now: no --vanilla').
blocked_vector(c_search_message, main, 'search_message; now: execute/2 clause rejected').
blocked_vector(c_search_message_empty, main, 'search_message_empty; now: execute/2 clause rejected').
blocked_vector(c_commit, main, 'commit; now: execute/2 clause rejected').
blocked_vector(c_no_commit, main, 'no_commit; now: execute/2 clause rejected').
blocked_vector(c_no_commit, vanilla, 'no_commit; now: no --vanilla').
blocked_vector(c_searchc, main, 'searchc; now: execute/2 clause rejected').
blocked_vector(c_wait, main, 'wait; now: execute/2 clause rejected').
blocked_vector(c_some_atom, main, 'some_atom; now: execute/2 clause rejected').
blocked_vector(c_some_atom, vanilla, 'some_atom; now: no --vanilla').
blocked_vector(c_all_atom, main, 'all_atom; now: execute/2 clause rejected').
blocked_vector(c_or_and_lists, main, 'or_and_lists; now: execute/2 clause rejected').
blocked_vector(c_or_and_lists, vanilla, 'or_and_lists; now: no --vanilla').
blocked_vector(c_impl, main, 'impl; now: execute/2 clause rejected').
blocked_vector(c_neg_proc, main, 'neg_proc; now: execute/2 clause rejected').
blocked_vector(c_neg_proc, vanilla, 'neg_proc; now: no --vanilla').
blocked_vector(c_fluent_arg, main, 'fluent_arg; now: execute/2 clause rejected').
blocked_vector(c_fluent_arg, vanilla, 'fluent_arg; now: no --vanilla').
blocked_vector(c_abort, main, 'abort; now: execute/2 clause rejected').
blocked_vector(c_abort_process, main, 'abort_process; now: execute/2 clause rejected').
blocked_vector(b_rel, main, 'eval_bat rel; now: execute/2 clause rejected').
blocked_vector(b_causes_false, main, 'eval_bat causes_false; now: execute/2 clause rejected').
blocked_vector(b_unknown, main, 'eval_bat unknown; now: execute/2 clause rejected').
blocked_vector(b_some_sort, main, 'eval_bat some_sort; now: execute/2 clause rejected').
blocked_vector(b_pi_sort, main, 'eval_bat pi_sort; now: execute/2 clause rejected').
blocked_vector(b_done, main, 'eval_bat done; now: execute/2 clause rejected').
blocked_vector(b_cache, main, 'eval_bat cache; now: execute/2 clause rejected').
blocked_vector(b_all_sort, main, 'eval_bat all_sort; now: execute/2 clause rejected').
blocked_vector(s_door_open, main, 'sensing, door_open; now: no --sensing').
blocked_vector(s_door_closed, main, 'sensing, door_closed; now: no --sensing').
blocked_vector(s_thermo_hot, main, 'sensing, thermo_hot; now: no --sensing').
blocked_vector(s_thermo_mild, main, 'sensing, thermo_mild; now: no --sensing').
blocked_vector(s_know, main, 'sensing, know; now: no --sensing').
blocked_vector(s_kwhether, main, 'sensing, kwhether; now: no --sensing').
blocked_vector(s_case, main, 'sensing, case; now: no --sensing').
blocked_vector(sp_once, main, 'senses/2, once; now: no --sensing').
blocked_vector(sp_once, vanilla, 'senses/2, once; now: no --vanilla').
blocked_vector(sp_until_open, main, 'senses/2, until_open; now: no --sensing').
blocked_vector(sp_until_open, vanilla, 'senses/2, until_open; now: no --vanilla').
blocked_vector(replan, main, 'search/1 replanning when an exogenous event leaves the path; now: no --exog').
blocked_vector(replan, vanilla, 'search/1 replanning when an exogenous event leaves the path; now: no --vanilla').
blocked_vector(replan_ok, main, 'search/1 following its plan with exogenous events; now: no --exog').
blocked_vector(replan_ok, vanilla, 'search/1 following its plan with exogenous events; now: no --vanilla').
