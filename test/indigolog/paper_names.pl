/*  paper_names.pl - a lamp, with the causal laws under the paper's name.

    Written for QGolog's IndiGolog test vectors.  The paper ("Reasoning for
    Moving Blocks Problem") writes causal laws as causal_val/4; IndiGolog
    knows them as causes_val/4.  QGolog reads both.  The expected runs are
    IndiGolog's runs of this file with causal_val renamed causes_val (the
    vector's option paper_names), under both interpreters.

    Exercises: causal_val/4 with a condition on the action's argument and
    on another fluent, a fluent whose value is a number.
*/

prim_action(press).
prim_action(dim(N)) :- member(N, [1, 2, 3]).
prim_action(report(_)).

prim_fluent(lamp).
prim_fluent(level).

initially(lamp, off).
initially(level, 0).

causal_val(press, lamp, on, lamp = off).
causal_val(press, lamp, off, lamp = on).
causal_val(press, level, 3, lamp = off).
causal_val(press, level, 0, lamp = on).
causal_val(dim(N), level, L, and(lamp = on, L is max(0, level - N))).

poss(press, true).
poss(dim(N), level >= N).
poss(report(_), true).

proc(main, [press, dim(2), while(level > 0, dim(1)), press, press, dim(3),
            if(and(lamp = on, level = 0), report(dark), report(lit))]).
