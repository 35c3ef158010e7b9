	switch (t->back) {
	default: Uerror("bad return move");
	case  0: goto R999; /* nothing to undo */

		 /* CLAIM answered_or_warned */
;
		;
		;
		;
		;
		;
		;
		;
		
	case 7: // STATE 20
		;
		p_restor(II);
		;
		;
		goto R999;

		 /* PROC :init: */

	case 8: // STATE 1
		;
		;
		delproc(0, now._nr_pr-1);
		;
		goto R999;

	case 9: // STATE 2
		;
		;
		delproc(0, now._nr_pr-1);
		;
		goto R999;

	case 10: // STATE 3
		;
		;
		delproc(0, now._nr_pr-1);
		;
		goto R999;

	case 11: // STATE 4
		;
		;
		delproc(0, now._nr_pr-1);
		;
		goto R999;

	case 12: // STATE 5
		;
		;
		delproc(0, now._nr_pr-1);
		;
		goto R999;

	case 13: // STATE 6
		;
		;
		delproc(0, now._nr_pr-1);
		;
		goto R999;

	case 14: // STATE 8
		;
		p_restor(II);
		;
		;
		goto R999;

		 /* PROC Monitor */
;
		
	case 15: // STATE 1
		goto R999;
;
		
	case 16: // STATE 4
		goto R999;

	case 17: // STATE 11
		;
		p_restor(II);
		;
		;
		goto R999;

		 /* PROC Agent */
;
		;
		
	case 19: // STATE 3
		;
		now.inq[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[3];
		XX = 1;
		unrecv(now.link[ Index(((0*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, ((P0 *)_this)->k, 1);
		unrecv(now.link[ Index(((0*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, ((int)((P0 *)_this)->x), 0);
		unrecv(now.link[ Index(((0*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, ((int)((P0 *)_this)->y), 0);
		((P0 *)_this)->k = trpt->bup.ovals[0];
		((P0 *)_this)->x = trpt->bup.ovals[1];
		((P0 *)_this)->y = trpt->bup.ovals[2];
		;
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 20: // STATE 4
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 21: // STATE 5
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 22: // STATE 6
		goto R999;
;
		
	case 23: // STATE 186
		goto R999;

	case 24: // STATE 9
		;
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[1];
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 25: // STATE 11
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 27: // STATE 19
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 28: // STATE 19
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 29: // STATE 19
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 30: // STATE 25
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 31: // STATE 26
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 32: // STATE 33
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 33: // STATE 33
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 34: // STATE 33
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 37: // STATE 36
		goto R999;

	case 38: // STATE 49
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 39: // STATE 49
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 40: // STATE 49
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 41: // STATE 49
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		
	case 42: // STATE 57
		goto R999;
;
		;
		
	case 44: // STATE 63
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 45: // STATE 74
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 46: // STATE 74
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 47: // STATE 74
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 48: // STATE 74
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		
	case 51: // STATE 175
		;
		((P0 *)_this)->j = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 52: // STATE 91
		;
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 53: // STATE 93
		;
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 54: // STATE 100
		;
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 56: // STATE 126
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 57: // STATE 126
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 58: // STATE 126
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 59: // STATE 126
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 60: // STATE 126
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 61: // STATE 126
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 62: // STATE 126
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 65: // STATE 129
		goto R999;

	case 66: // STATE 142
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 67: // STATE 142
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 68: // STATE 142
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 69: // STATE 142
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 70: // STATE 148
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 72: // STATE 175
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 73: // STATE 152
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 74: // STATE 175
		;
		((P0 *)_this)->j = trpt->bup.ovals[3];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 75: // STATE 175
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 76: // STATE 175
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 77: // STATE 175
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 78: // STATE 175
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		
	case 79: // STATE 182
		goto R999;
;
		
	case 80: // STATE 365
		goto R999;

	case 81: // STATE 188
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 82: // STATE 189
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 83: // STATE 192
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		
	case 85: // STATE 212
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 86: // STATE 212
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 87: // STATE 212
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 89: // STATE 217
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreq[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 91: // STATE 225
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.cand[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 92: // STATE 225
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 93: // STATE 225
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 94: // STATE 255
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 95: // STATE 255
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 96: // STATE 255
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 97: // STATE 255
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 98: // STATE 255
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 99: // STATE 255
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 100: // STATE 255
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 103: // STATE 258
		goto R999;

	case 104: // STATE 271
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 105: // STATE 271
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 106: // STATE 271
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 107: // STATE 271
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 108: // STATE 277
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 110: // STATE 281
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 111: // STATE 285
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 112: // STATE 298
		goto R999;

	case 113: // STATE 300
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 114: // STATE 301
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 115: // STATE 302
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 116: // STATE 303
		goto R999;
;
		
	case 117: // STATE 315
		goto R999;

	case 118: // STATE 305
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 119: // STATE 309
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 120: // STATE 311
		goto R999;

	case 121: // STATE 317
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		;
		
	case 123: // STATE 319
		goto R999;
;
		
	case 124: // STATE 347
		goto R999;

	case 125: // STATE 320
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;

	case 126: // STATE 322
		;
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 127: // STATE 324
		goto R999;

	case 128: // STATE 327
		;
		now.inq[0] = trpt->bup.oval;
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]);
		;
		goto R999;
;
		
	case 129: // STATE 329
		goto R999;

	case 130: // STATE 335
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 131: // STATE 336
		goto R999;

	case 132: // STATE 339
		;
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 133: // STATE 341
		;
		now.answered[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 134: // STATE 343
		goto R999;

	case 135: // STATE 349
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 136: // STATE 352
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 137: // STATE 354
		;
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 138: // STATE 356
		goto R999;
;
		
	case 139: // STATE 362
		goto R999;
;
		
	case 140: // STATE 360
		goto R999;

	case 141: // STATE 369
		;
		now.inq[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[3];
		XX = 1;
		unrecv(now.link[ Index(((1*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, ((P0 *)_this)->k, 1);
		unrecv(now.link[ Index(((1*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, ((int)((P0 *)_this)->x), 0);
		unrecv(now.link[ Index(((1*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, ((int)((P0 *)_this)->y), 0);
		((P0 *)_this)->k = trpt->bup.ovals[0];
		((P0 *)_this)->x = trpt->bup.ovals[1];
		((P0 *)_this)->y = trpt->bup.ovals[2];
		;
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 142: // STATE 370
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 143: // STATE 371
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 144: // STATE 372
		goto R999;
;
		
	case 145: // STATE 552
		goto R999;

	case 146: // STATE 375
		;
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[1];
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 147: // STATE 377
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 149: // STATE 385
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 150: // STATE 385
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 151: // STATE 385
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 152: // STATE 391
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 153: // STATE 392
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 154: // STATE 399
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 155: // STATE 399
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 156: // STATE 399
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 159: // STATE 402
		goto R999;

	case 160: // STATE 415
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 161: // STATE 415
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 162: // STATE 415
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 163: // STATE 415
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		
	case 164: // STATE 423
		goto R999;
;
		;
		
	case 166: // STATE 429
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 167: // STATE 440
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 168: // STATE 440
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 169: // STATE 440
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 170: // STATE 440
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		
	case 173: // STATE 541
		;
		((P0 *)_this)->j = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 174: // STATE 457
		;
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 175: // STATE 459
		;
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 176: // STATE 466
		;
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 178: // STATE 492
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 179: // STATE 492
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 180: // STATE 492
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 181: // STATE 492
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 182: // STATE 492
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 183: // STATE 492
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 184: // STATE 492
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 187: // STATE 495
		goto R999;

	case 188: // STATE 508
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 189: // STATE 508
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 190: // STATE 508
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 191: // STATE 508
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 192: // STATE 514
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 194: // STATE 541
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 195: // STATE 518
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 196: // STATE 541
		;
		((P0 *)_this)->j = trpt->bup.ovals[3];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 197: // STATE 541
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 198: // STATE 541
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 199: // STATE 541
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 200: // STATE 541
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		
	case 201: // STATE 548
		goto R999;
;
		
	case 202: // STATE 731
		goto R999;

	case 203: // STATE 554
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 204: // STATE 555
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 205: // STATE 558
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		
	case 207: // STATE 578
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 208: // STATE 578
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 209: // STATE 578
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 211: // STATE 583
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreq[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 213: // STATE 591
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.cand[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 214: // STATE 591
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 215: // STATE 591
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 216: // STATE 621
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 217: // STATE 621
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 218: // STATE 621
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 219: // STATE 621
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 220: // STATE 621
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 221: // STATE 621
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 222: // STATE 621
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 225: // STATE 624
		goto R999;

	case 226: // STATE 637
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 227: // STATE 637
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 228: // STATE 637
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 229: // STATE 637
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 230: // STATE 643
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 232: // STATE 647
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 233: // STATE 651
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 234: // STATE 664
		goto R999;

	case 235: // STATE 666
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 236: // STATE 667
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 237: // STATE 668
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 238: // STATE 669
		goto R999;
;
		
	case 239: // STATE 681
		goto R999;

	case 240: // STATE 671
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 241: // STATE 675
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 242: // STATE 677
		goto R999;

	case 243: // STATE 683
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		;
		
	case 245: // STATE 685
		goto R999;
;
		
	case 246: // STATE 713
		goto R999;

	case 247: // STATE 686
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;

	case 248: // STATE 688
		;
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 249: // STATE 690
		goto R999;

	case 250: // STATE 693
		;
		now.inq[1] = trpt->bup.oval;
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]);
		;
		goto R999;
;
		
	case 251: // STATE 695
		goto R999;

	case 252: // STATE 701
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 253: // STATE 702
		goto R999;

	case 254: // STATE 705
		;
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 255: // STATE 707
		;
		now.answered[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 256: // STATE 709
		goto R999;

	case 257: // STATE 715
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 258: // STATE 718
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 259: // STATE 720
		;
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 260: // STATE 722
		goto R999;
;
		
	case 261: // STATE 728
		goto R999;
;
		
	case 262: // STATE 726
		goto R999;

	case 263: // STATE 735
		;
		now.inq[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[3];
		XX = 1;
		unrecv(now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, ((P0 *)_this)->k, 1);
		unrecv(now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, ((int)((P0 *)_this)->x), 0);
		unrecv(now.link[ Index(((2*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, ((int)((P0 *)_this)->y), 0);
		((P0 *)_this)->k = trpt->bup.ovals[0];
		((P0 *)_this)->x = trpt->bup.ovals[1];
		((P0 *)_this)->y = trpt->bup.ovals[2];
		;
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 264: // STATE 736
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 265: // STATE 737
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 266: // STATE 738
		goto R999;
;
		
	case 267: // STATE 918
		goto R999;

	case 268: // STATE 741
		;
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[1];
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 269: // STATE 743
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 271: // STATE 751
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 272: // STATE 751
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 273: // STATE 751
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 274: // STATE 757
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 275: // STATE 758
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 276: // STATE 765
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 277: // STATE 765
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 278: // STATE 765
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 281: // STATE 768
		goto R999;

	case 282: // STATE 781
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 283: // STATE 781
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 284: // STATE 781
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 285: // STATE 781
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		
	case 286: // STATE 789
		goto R999;
;
		;
		
	case 288: // STATE 795
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 289: // STATE 806
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 290: // STATE 806
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 291: // STATE 806
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 292: // STATE 806
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		
	case 295: // STATE 907
		;
		((P0 *)_this)->j = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 296: // STATE 823
		;
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 297: // STATE 825
		;
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 298: // STATE 832
		;
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 300: // STATE 858
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 301: // STATE 858
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 302: // STATE 858
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 303: // STATE 858
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 304: // STATE 858
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 305: // STATE 858
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 306: // STATE 858
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 309: // STATE 861
		goto R999;

	case 310: // STATE 874
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 311: // STATE 874
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 312: // STATE 874
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 313: // STATE 874
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 314: // STATE 880
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 316: // STATE 907
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 317: // STATE 884
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 318: // STATE 907
		;
		((P0 *)_this)->j = trpt->bup.ovals[3];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 319: // STATE 907
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 320: // STATE 907
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 321: // STATE 907
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 322: // STATE 907
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		
	case 323: // STATE 914
		goto R999;
;
		
	case 324: // STATE 1097
		goto R999;

	case 325: // STATE 920
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 326: // STATE 921
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 327: // STATE 924
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		
	case 329: // STATE 944
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 330: // STATE 944
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 331: // STATE 944
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 333: // STATE 949
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreq[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 335: // STATE 957
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.cand[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 336: // STATE 957
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 337: // STATE 957
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 338: // STATE 987
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 339: // STATE 987
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 340: // STATE 987
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 341: // STATE 987
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 342: // STATE 987
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 343: // STATE 987
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 344: // STATE 987
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 347: // STATE 990
		goto R999;

	case 348: // STATE 1003
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 349: // STATE 1003
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 350: // STATE 1003
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 351: // STATE 1003
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 352: // STATE 1009
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 354: // STATE 1013
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 355: // STATE 1017
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+2), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 356: // STATE 1030
		goto R999;

	case 357: // STATE 1032
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 358: // STATE 1033
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 359: // STATE 1034
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 360: // STATE 1035
		goto R999;
;
		
	case 361: // STATE 1047
		goto R999;

	case 362: // STATE 1037
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 363: // STATE 1041
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 364: // STATE 1043
		goto R999;

	case 365: // STATE 1049
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		;
		
	case 367: // STATE 1051
		goto R999;
;
		
	case 368: // STATE 1079
		goto R999;

	case 369: // STATE 1052
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;

	case 370: // STATE 1054
		;
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 371: // STATE 1056
		goto R999;

	case 372: // STATE 1059
		;
		now.inq[2] = trpt->bup.oval;
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+2), 36) ]);
		;
		goto R999;
;
		
	case 373: // STATE 1061
		goto R999;

	case 374: // STATE 1067
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 375: // STATE 1068
		goto R999;

	case 376: // STATE 1071
		;
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 377: // STATE 1073
		;
		now.answered[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 378: // STATE 1075
		goto R999;

	case 379: // STATE 1081
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 380: // STATE 1084
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 381: // STATE 1086
		;
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 382: // STATE 1088
		goto R999;
;
		
	case 383: // STATE 1094
		goto R999;
;
		
	case 384: // STATE 1092
		goto R999;

	case 385: // STATE 1101
		;
		now.inq[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[3];
		XX = 1;
		unrecv(now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, ((P0 *)_this)->k, 1);
		unrecv(now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, ((int)((P0 *)_this)->x), 0);
		unrecv(now.link[ Index(((3*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, ((int)((P0 *)_this)->y), 0);
		((P0 *)_this)->k = trpt->bup.ovals[0];
		((P0 *)_this)->x = trpt->bup.ovals[1];
		((P0 *)_this)->y = trpt->bup.ovals[2];
		;
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 386: // STATE 1102
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 387: // STATE 1103
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 388: // STATE 1104
		goto R999;
;
		
	case 389: // STATE 1284
		goto R999;

	case 390: // STATE 1107
		;
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[1];
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 391: // STATE 1109
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 393: // STATE 1117
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 394: // STATE 1117
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 395: // STATE 1117
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 396: // STATE 1123
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 397: // STATE 1124
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 398: // STATE 1131
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 399: // STATE 1131
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 400: // STATE 1131
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 403: // STATE 1134
		goto R999;

	case 404: // STATE 1147
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 405: // STATE 1147
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 406: // STATE 1147
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 407: // STATE 1147
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		
	case 408: // STATE 1155
		goto R999;
;
		;
		
	case 410: // STATE 1161
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 411: // STATE 1172
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 412: // STATE 1172
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 413: // STATE 1172
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 414: // STATE 1172
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		
	case 417: // STATE 1273
		;
		((P0 *)_this)->j = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 418: // STATE 1189
		;
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 419: // STATE 1191
		;
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 420: // STATE 1198
		;
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 422: // STATE 1224
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 423: // STATE 1224
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 424: // STATE 1224
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 425: // STATE 1224
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 426: // STATE 1224
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 427: // STATE 1224
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 428: // STATE 1224
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 431: // STATE 1227
		goto R999;

	case 432: // STATE 1240
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 433: // STATE 1240
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 434: // STATE 1240
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 435: // STATE 1240
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 436: // STATE 1246
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 438: // STATE 1273
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 439: // STATE 1250
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 440: // STATE 1273
		;
		((P0 *)_this)->j = trpt->bup.ovals[3];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 441: // STATE 1273
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 442: // STATE 1273
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 443: // STATE 1273
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 444: // STATE 1273
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		
	case 445: // STATE 1280
		goto R999;
;
		
	case 446: // STATE 1463
		goto R999;

	case 447: // STATE 1286
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 448: // STATE 1287
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 449: // STATE 1290
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		
	case 451: // STATE 1310
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 452: // STATE 1310
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 453: // STATE 1310
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 455: // STATE 1315
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreq[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 457: // STATE 1323
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.cand[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 458: // STATE 1323
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 459: // STATE 1323
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 460: // STATE 1353
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 461: // STATE 1353
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 462: // STATE 1353
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 463: // STATE 1353
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 464: // STATE 1353
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 465: // STATE 1353
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 466: // STATE 1353
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 469: // STATE 1356
		goto R999;

	case 470: // STATE 1369
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 471: // STATE 1369
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 472: // STATE 1369
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 473: // STATE 1369
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 474: // STATE 1375
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 476: // STATE 1379
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 477: // STATE 1383
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+3), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 478: // STATE 1396
		goto R999;

	case 479: // STATE 1398
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 480: // STATE 1399
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 481: // STATE 1400
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 482: // STATE 1401
		goto R999;
;
		
	case 483: // STATE 1413
		goto R999;

	case 484: // STATE 1403
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 485: // STATE 1407
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 486: // STATE 1409
		goto R999;

	case 487: // STATE 1415
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		;
		
	case 489: // STATE 1417
		goto R999;
;
		
	case 490: // STATE 1445
		goto R999;

	case 491: // STATE 1418
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;

	case 492: // STATE 1420
		;
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 493: // STATE 1422
		goto R999;

	case 494: // STATE 1425
		;
		now.inq[3] = trpt->bup.oval;
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+3), 36) ]);
		;
		goto R999;
;
		
	case 495: // STATE 1427
		goto R999;

	case 496: // STATE 1433
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 497: // STATE 1434
		goto R999;

	case 498: // STATE 1437
		;
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 499: // STATE 1439
		;
		now.answered[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 500: // STATE 1441
		goto R999;

	case 501: // STATE 1447
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 502: // STATE 1450
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 503: // STATE 1452
		;
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 504: // STATE 1454
		goto R999;
;
		
	case 505: // STATE 1460
		goto R999;
;
		
	case 506: // STATE 1458
		goto R999;

	case 507: // STATE 1467
		;
		now.inq[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[3];
		XX = 1;
		unrecv(now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, ((P0 *)_this)->k, 1);
		unrecv(now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, ((int)((P0 *)_this)->x), 0);
		unrecv(now.link[ Index(((4*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, ((int)((P0 *)_this)->y), 0);
		((P0 *)_this)->k = trpt->bup.ovals[0];
		((P0 *)_this)->x = trpt->bup.ovals[1];
		((P0 *)_this)->y = trpt->bup.ovals[2];
		;
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 508: // STATE 1468
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 509: // STATE 1469
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 510: // STATE 1470
		goto R999;
;
		
	case 511: // STATE 1650
		goto R999;

	case 512: // STATE 1473
		;
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[1];
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 513: // STATE 1475
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 515: // STATE 1483
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 516: // STATE 1483
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 517: // STATE 1483
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 518: // STATE 1489
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 519: // STATE 1490
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 520: // STATE 1497
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 521: // STATE 1497
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 522: // STATE 1497
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 525: // STATE 1500
		goto R999;

	case 526: // STATE 1513
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 527: // STATE 1513
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 528: // STATE 1513
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 529: // STATE 1513
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		
	case 530: // STATE 1521
		goto R999;
;
		;
		
	case 532: // STATE 1527
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 533: // STATE 1538
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 534: // STATE 1538
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 535: // STATE 1538
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 536: // STATE 1538
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		
	case 539: // STATE 1639
		;
		((P0 *)_this)->j = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 540: // STATE 1555
		;
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 541: // STATE 1557
		;
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 542: // STATE 1564
		;
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 544: // STATE 1590
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 545: // STATE 1590
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 546: // STATE 1590
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 547: // STATE 1590
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 548: // STATE 1590
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 549: // STATE 1590
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 550: // STATE 1590
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 553: // STATE 1593
		goto R999;

	case 554: // STATE 1606
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 555: // STATE 1606
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 556: // STATE 1606
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 557: // STATE 1606
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 558: // STATE 1612
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 560: // STATE 1639
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 561: // STATE 1616
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 562: // STATE 1639
		;
		((P0 *)_this)->j = trpt->bup.ovals[3];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 563: // STATE 1639
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 564: // STATE 1639
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 565: // STATE 1639
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 566: // STATE 1639
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		
	case 567: // STATE 1646
		goto R999;
;
		
	case 568: // STATE 1829
		goto R999;

	case 569: // STATE 1652
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 570: // STATE 1653
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 571: // STATE 1656
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		
	case 573: // STATE 1676
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 574: // STATE 1676
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 575: // STATE 1676
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 577: // STATE 1681
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreq[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 579: // STATE 1689
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.cand[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 580: // STATE 1689
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 581: // STATE 1689
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 582: // STATE 1719
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 583: // STATE 1719
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 584: // STATE 1719
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 585: // STATE 1719
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 586: // STATE 1719
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 587: // STATE 1719
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 588: // STATE 1719
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 591: // STATE 1722
		goto R999;

	case 592: // STATE 1735
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 593: // STATE 1735
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 594: // STATE 1735
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 595: // STATE 1735
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 596: // STATE 1741
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 598: // STATE 1745
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 599: // STATE 1749
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+4), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 600: // STATE 1762
		goto R999;

	case 601: // STATE 1764
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 602: // STATE 1765
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 603: // STATE 1766
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 604: // STATE 1767
		goto R999;
;
		
	case 605: // STATE 1779
		goto R999;

	case 606: // STATE 1769
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 607: // STATE 1773
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 608: // STATE 1775
		goto R999;

	case 609: // STATE 1781
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		;
		
	case 611: // STATE 1783
		goto R999;
;
		
	case 612: // STATE 1811
		goto R999;

	case 613: // STATE 1784
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;

	case 614: // STATE 1786
		;
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 615: // STATE 1788
		goto R999;

	case 616: // STATE 1791
		;
		now.inq[4] = trpt->bup.oval;
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+4), 36) ]);
		;
		goto R999;
;
		
	case 617: // STATE 1793
		goto R999;

	case 618: // STATE 1799
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 619: // STATE 1800
		goto R999;

	case 620: // STATE 1803
		;
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 621: // STATE 1805
		;
		now.answered[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 622: // STATE 1807
		goto R999;

	case 623: // STATE 1813
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 624: // STATE 1816
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 625: // STATE 1818
		;
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 626: // STATE 1820
		goto R999;
;
		
	case 627: // STATE 1826
		goto R999;
;
		
	case 628: // STATE 1824
		goto R999;

	case 629: // STATE 1833
		;
		now.inq[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[3];
		XX = 1;
		unrecv(now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 0, ((P0 *)_this)->k, 1);
		unrecv(now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 1, ((int)((P0 *)_this)->x), 0);
		unrecv(now.link[ Index(((5*6)+((int)((P0 *)_this)->me)), 36) ], XX-1, 2, ((int)((P0 *)_this)->y), 0);
		((P0 *)_this)->k = trpt->bup.ovals[0];
		((P0 *)_this)->x = trpt->bup.ovals[1];
		((P0 *)_this)->y = trpt->bup.ovals[2];
		;
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 630: // STATE 1834
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 631: // STATE 1835
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 632: // STATE 1836
		goto R999;
;
		
	case 633: // STATE 2016
		goto R999;

	case 634: // STATE 1839
		;
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[1];
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->x), 36) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 635: // STATE 1841
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 637: // STATE 1849
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 638: // STATE 1849
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 639: // STATE 1849
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 640: // STATE 1855
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 641: // STATE 1856
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 642: // STATE 1863
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 643: // STATE 1863
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 644: // STATE 1863
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 647: // STATE 1866
		goto R999;

	case 648: // STATE 1879
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 649: // STATE 1879
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 650: // STATE 1879
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 651: // STATE 1879
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		
	case 652: // STATE 1887
		goto R999;
;
		;
		
	case 654: // STATE 1893
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 655: // STATE 1904
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 656: // STATE 1904
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 657: // STATE 1904
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 658: // STATE 1904
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		
	case 661: // STATE 2005
		;
		((P0 *)_this)->j = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 662: // STATE 1921
		;
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 663: // STATE 1923
		;
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 664: // STATE 1930
		;
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 666: // STATE 1956
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 667: // STATE 1956
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 668: // STATE 1956
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 669: // STATE 1956
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 670: // STATE 1956
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 671: // STATE 1956
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 672: // STATE 1956
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 675: // STATE 1959
		goto R999;

	case 676: // STATE 1972
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 677: // STATE 1972
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 678: // STATE 1972
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 679: // STATE 1972
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 680: // STATE 1978
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 682: // STATE 2005
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 683: // STATE 1982
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 684: // STATE 2005
		;
		((P0 *)_this)->j = trpt->bup.ovals[3];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 685: // STATE 2005
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 686: // STATE 2005
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 687: // STATE 2005
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 688: // STATE 2005
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		
	case 689: // STATE 2012
		goto R999;
;
		
	case 690: // STATE 2195
		goto R999;

	case 691: // STATE 2018
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 692: // STATE 2019
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;

	case 693: // STATE 2022
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		
	case 695: // STATE 2042
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 696: // STATE 2042
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 697: // STATE 2042
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 699: // STATE 2047
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreq[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 701: // STATE 2055
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.cand[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 702: // STATE 2055
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 703: // STATE 2055
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 704: // STATE 2085
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 705: // STATE 2085
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 706: // STATE 2085
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 707: // STATE 2085
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 708: // STATE 2085
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 709: // STATE 2085
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 710: // STATE 2085
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 713: // STATE 2088
		goto R999;

	case 714: // STATE 2101
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 715: // STATE 2101
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 716: // STATE 2101
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 717: // STATE 2101
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 718: // STATE 2107
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 720: // STATE 2111
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 721: // STATE 2115
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+5), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 722: // STATE 2128
		goto R999;

	case 723: // STATE 2130
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 724: // STATE 2131
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 725: // STATE 2132
		;
	/* 0 */	((P0 *)_this)->x = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 726: // STATE 2133
		goto R999;
;
		
	case 727: // STATE 2145
		goto R999;

	case 728: // STATE 2135
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 729: // STATE 2139
		;
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		
	case 730: // STATE 2141
		goto R999;

	case 731: // STATE 2147
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;
;
		;
		;
		
	case 733: // STATE 2149
		goto R999;
;
		
	case 734: // STATE 2177
		goto R999;

	case 735: // STATE 2150
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;

	case 736: // STATE 2152
		;
		now.rextra[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 737: // STATE 2154
		goto R999;

	case 738: // STATE 2157
		;
		now.inq[5] = trpt->bup.oval;
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+5), 36) ]);
		;
		goto R999;
;
		
	case 739: // STATE 2159
		goto R999;

	case 740: // STATE 2165
		;
	/* 0 */	((P0 *)_this)->y = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 741: // STATE 2166
		goto R999;

	case 742: // STATE 2169
		;
		now.rhelper[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->y), 4) ] = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 743: // STATE 2171
		;
		now.answered[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 744: // STATE 2173
		goto R999;

	case 745: // STATE 2179
		;
	/* 0 */	((P0 *)_this)->k = trpt->bup.oval;
		;
		;
		goto R999;

	case 746: // STATE 2182
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->x), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 747: // STATE 2184
		;
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 748: // STATE 2186
		goto R999;
;
		
	case 749: // STATE 2192
		goto R999;
;
		
	case 750: // STATE 2190
		goto R999;
;
		;
		
	case 752: // STATE 2200
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.warned[ Index((((P0 *)_this)->me^1), 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		;
		;
		;
		
	case 755: // STATE 2203
		goto R999;

	case 756: // STATE 2216
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 757: // STATE 2216
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 758: // STATE 2216
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 759: // STATE 2216
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		
	case 761: // STATE 2223
		goto R999;
;
		
	case 762: // STATE 2403
		goto R999;

	case 763: // STATE 2226
		;
		now.kc[ Index(((((P0 *)_this)->me*6)+(((P0 *)_this)->me^1)), 36) ] = trpt->bup.ovals[1];
		now.kf[ Index(((((P0 *)_this)->me*6)+(((P0 *)_this)->me^1)), 36) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 764: // STATE 2228
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 766: // STATE 2236
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 767: // STATE 2236
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 768: // STATE 2236
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 770: // STATE 2243
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 771: // STATE 2250
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 772: // STATE 2250
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 773: // STATE 2250
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 776: // STATE 2253
		goto R999;

	case 777: // STATE 2266
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 778: // STATE 2266
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 779: // STATE 2266
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 780: // STATE 2266
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		
	case 781: // STATE 2274
		goto R999;
;
		
	case 782: // STATE 2401
		goto R999;
;
		;
		
	case 784: // STATE 2280
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+(((P0 *)_this)->me^1)), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+(((P0 *)_this)->me^1)), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 785: // STATE 2291
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 786: // STATE 2291
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 787: // STATE 2291
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 788: // STATE 2291
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		
	case 791: // STATE 2392
		;
		((P0 *)_this)->j = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 792: // STATE 2308
		;
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 793: // STATE 2310
		;
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 794: // STATE 2317
		;
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 796: // STATE 2343
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 797: // STATE 2343
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 798: // STATE 2343
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 799: // STATE 2343
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 800: // STATE 2343
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 801: // STATE 2343
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 802: // STATE 2343
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 805: // STATE 2346
		goto R999;

	case 806: // STATE 2359
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 807: // STATE 2359
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 808: // STATE 2359
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 809: // STATE 2359
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 810: // STATE 2365
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 812: // STATE 2392
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 813: // STATE 2369
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 814: // STATE 2392
		;
		((P0 *)_this)->j = trpt->bup.ovals[3];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 815: // STATE 2392
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 816: // STATE 2392
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 817: // STATE 2392
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 818: // STATE 2392
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		
	case 819: // STATE 2399
		goto R999;
;
		;
		
	case 821: // STATE 2409
		;
		now.failed_ever[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[1];
		now.nfail = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 822: // STATE 2410
		;
		now.broken[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;

	case 823: // STATE 2412
		;
		now.ractive[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;

	case 824: // STATE 2416
		;
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[2];
		now.served[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;

	case 825: // STATE 2420
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.warned[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		;
		;
		;
		
	case 828: // STATE 2423
		goto R999;

	case 829: // STATE 2436
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 830: // STATE 2436
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 831: // STATE 2436
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 832: // STATE 2436
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 834: // STATE 2446
		;
		now.kc[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->me), 36) ] = trpt->bup.ovals[1];
		now.kf[ Index(((((P0 *)_this)->me*6)+((P0 *)_this)->me), 36) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 835: // STATE 2448
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 837: // STATE 2456
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.rreplied[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 838: // STATE 2456
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 839: // STATE 2456
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 841: // STATE 2463
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 842: // STATE 2470
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 843: // STATE 2470
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 844: // STATE 2470
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 847: // STATE 2473
		goto R999;

	case 848: // STATE 2486
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 849: // STATE 2486
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 850: // STATE 2486
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 851: // STATE 2486
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 853: // STATE 2500
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->me), 12) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->me), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 854: // STATE 2511
		;
		((P0 *)_this)->j = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 855: // STATE 2511
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 856: // STATE 2511
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 857: // STATE 2511
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		
	case 860: // STATE 2612
		;
		((P0 *)_this)->j = trpt->bup.ovals[12];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[11];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[10];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[9];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[8];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[7];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[6];
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[5];
		now.winner[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[4];
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[3];
		now.dec[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.hreq[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 13);
		goto R999;

	case 861: // STATE 2528
		;
		now.cand[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 862: // STATE 2530
		;
		now.hw[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 863: // STATE 2537
		;
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 865: // STATE 2563
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 866: // STATE 2563
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 867: // STATE 2563
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 868: // STATE 2563
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 869: // STATE 2563
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 870: // STATE 2563
		;
		((P0 *)_this)->i = trpt->bup.ovals[3];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		((P0 *)_this)->cost = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 871: // STATE 2563
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.mserv[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.bsent[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 874: // STATE 2566
		goto R999;

	case 875: // STATE 2579
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 876: // STATE 2579
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 877: // STATE 2579
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 878: // STATE 2579
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 879: // STATE 2585
		;
		now.ex[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 881: // STATE 2612
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 882: // STATE 2589
		;
		now.bfrom[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 883: // STATE 2612
		;
		((P0 *)_this)->j = trpt->bup.ovals[3];
		now.bbid[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[2];
		now.bcost[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[1];
		now.anyb[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->j), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 4);
		goto R999;

	case 884: // STATE 2612
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 885: // STATE 2612
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 886: // STATE 2612
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 887: // STATE 2612
		;
		((P0 *)_this)->j = trpt->bup.oval;
		;
		goto R999;

	case 888: // STATE 2626
		;
		now.crashed[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;

	case 889: // STATE 2630
		;
	/* 0 */	((P0 *)_this)->me = trpt->bup.oval;
		;
		;
		goto R999;
;
		
	case 890: // STATE 2633
		goto R999;

	case 891: // STATE 2638
		;
		now.ractive[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;

	case 892: // STATE 2639
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 893: // STATE 2646
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 894: // STATE 2646
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 895: // STATE 2646
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 898: // STATE 2649
		goto R999;

	case 899: // STATE 2662
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 900: // STATE 2662
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 901: // STATE 2662
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 902: // STATE 2662
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 904: // STATE 2671
		;
		((P0 *)_this)->chi = trpt->bup.oval;
		;
		goto R999;

	case 905: // STATE 2678
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.rresends[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 906: // STATE 2678
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.requested[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 907: // STATE 2678
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 910: // STATE 2681
		goto R999;

	case 911: // STATE 2694
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 912: // STATE 2694
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 913: // STATE 2694
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 914: // STATE 2694
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 915: // STATE 2703
		;
		now.rloc[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;

	case 916: // STATE 2707
		;
		now.rinside[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[1];
		now.rloc[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 917: // STATE 2710
		;
		now.rloc[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.oval;
		;
		goto R999;

	case 918: // STATE 2711
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 921: // STATE 2714
		goto R999;

	case 922: // STATE 2727
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 923: // STATE 2727
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 924: // STATE 2727
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 925: // STATE 2727
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 926: // STATE 2734
		;
		now.rdone[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[1];
		now.ractive[ Index(((P0 *)_this)->me, 2) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		
	case 928: // STATE 2740
		;
		now.winner[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[2];
		now.hw[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		now.dec[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 931: // STATE 2743
		goto R999;
;
		
	case 932: // STATE 2838
		goto R999;

	case 933: // STATE 2745
		;
		now.served[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 934: // STATE 2747
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		;
		;
		;
		
	case 937: // STATE 2750
		goto R999;

	case 938: // STATE 2764
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;

	case 939: // STATE 2764
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 940: // STATE 2764
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 941: // STATE 2764
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 942: // STATE 2764
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 945: // STATE 2773
		goto R999;

	case 946: // STATE 2776
		;
		now.inq[0] = trpt->bup.oval;
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]);
		;
		goto R999;
;
		
	case 947: // STATE 2778
		goto R999;
;
		
	case 948: // STATE 2783
		goto R999;

	case 949: // STATE 2787
		;
		now.served[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		
	case 951: // STATE 2789
		goto R999;

	case 952: // STATE 2798
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[1];
		now.inq[0] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+0), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 953: // STATE 2798
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 954: // STATE 2798
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 955: // STATE 2800
		goto R999;

	case 956: // STATE 2805
		;
		now.fresh[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+0), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 957: // STATE 2807
		;
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;

	case 958: // STATE 2809
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		;
		;
		;
		
	case 961: // STATE 2812
		goto R999;

	case 962: // STATE 2826
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;

	case 963: // STATE 2826
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 964: // STATE 2826
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 965: // STATE 2826
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 966: // STATE 2826
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 967: // STATE 2834
		;
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 968: // STATE 2843
		goto R999;
;
		
	case 969: // STATE 2841
		goto R999;
;
		;
		
	case 971: // STATE 2849
		;
		now.winner[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[2];
		now.hw[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		now.dec[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;
;
		;
		;
		;
		;
		
	case 974: // STATE 2852
		goto R999;
;
		
	case 975: // STATE 2947
		goto R999;

	case 976: // STATE 2854
		;
		now.served[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 977: // STATE 2856
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		;
		;
		;
		
	case 980: // STATE 2859
		goto R999;

	case 981: // STATE 2873
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;

	case 982: // STATE 2873
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 983: // STATE 2873
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 984: // STATE 2873
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 985: // STATE 2873
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		;
		;
		
	case 988: // STATE 2882
		goto R999;

	case 989: // STATE 2885
		;
		now.inq[1] = trpt->bup.oval;
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]);
		;
		goto R999;
;
		
	case 990: // STATE 2887
		goto R999;
;
		
	case 991: // STATE 2892
		goto R999;

	case 992: // STATE 2896
		;
		now.served[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		;
		
	case 994: // STATE 2898
		goto R999;

	case 995: // STATE 2907
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[1];
		now.inq[1] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+1), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 996: // STATE 2907
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.oval;
		;
		goto R999;

	case 997: // STATE 2907
		;
		now.hreplied[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 998: // STATE 2909
		goto R999;

	case 999: // STATE 2914
		;
		now.fresh[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[1];
		now.served[ Index(((((P0 *)_this)->me*2)+1), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 1000: // STATE 2916
		;
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;

	case 1001: // STATE 2918
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		;
		;
		;
		
	case 1004: // STATE 2921
		goto R999;

	case 1005: // STATE 2935
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;

	case 1006: // STATE 2935
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 1007: // STATE 2935
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 1008: // STATE 2935
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 1009: // STATE 2935
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 1010: // STATE 2943
		;
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;
;
		
	case 1011: // STATE 2952
		goto R999;
;
		
	case 1012: // STATE 2950
		goto R999;

	case 1013: // STATE 2956
		;
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;
;
		;
		
	case 1015: // STATE 2959
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.atprov[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;
;
		;
		;
		;
		;
		
	case 1018: // STATE 2962
		goto R999;

	case 1019: // STATE 2976
		;
		((P0 *)_this)->i = trpt->bup.ovals[2];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[1];
		now.inq[ Index(((P0 *)_this)->i, 6) ] = trpt->bup.ovals[0];
		_m = unsend(now.link[ Index(((((int)((P0 *)_this)->me)*6)+((int)((P0 *)_this)->i)), 36) ]);
		;
		ungrab_ints(trpt->bup.ovals, 3);
		goto R999;

	case 1020: // STATE 2976
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 1021: // STATE 2976
		;
		((P0 *)_this)->i = trpt->bup.ovals[1];
		now.hreplied[ Index(((((P0 *)_this)->me*2)+((P0 *)_this)->i), 12) ] = trpt->bup.ovals[0];
		;
		ungrab_ints(trpt->bup.ovals, 2);
		goto R999;

	case 1022: // STATE 2976
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;

	case 1023: // STATE 2976
		;
		((P0 *)_this)->i = trpt->bup.oval;
		;
		goto R999;
;
		
	case 1024: // STATE 2984
		goto R999;

	case 1025: // STATE 2989
		;
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;

	case 1026: // STATE 2992
		;
		now.hloc[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;

	case 1027: // STATE 2995
		;
		now.fresh[ Index(((P0 *)_this)->me, 6) ] = trpt->bup.oval;
		;
		goto R999;

	case 1028: // STATE 3001
		;
		p_restor(II);
		;
		;
		goto R999;
	}

